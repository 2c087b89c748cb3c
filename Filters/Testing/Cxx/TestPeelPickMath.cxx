// Unit tests of the first-hit ray casting for picking (vtkPeelPickMath.h):
// the threshold crossing is found and interpolated exactly for a linear
// opacity ramp, a first sample above the threshold returns t0, misses and
// degenerate steps return no hit, the maximum along a ray leaves empty
// samples out and prefers the nearest of equal maxima, and the outward normal of a linear
// function is exact (a zero gradient is refused).
#include "PeelTestCheck.h"
#include "vtkPeelPickMath.h"

#include <cmath>
#include <iostream>

namespace
{
using peeltest::Check;
}

int TestPeelPickMath(int, char*[])
{
  using namespace vtkPeelMath;
  const glm::dvec3 a(0.0, 0.0, 0.0), b(10.0, 0.0, 0.0);

  // Opacity ramps linearly from 0 at x = 4 to 1 at x = 6: the 0.25 crossing
  // is at x = 4.5 (t = 0.45), found exactly by the linear backtrack.
  auto ramp = [](const glm::dvec3& p) { return std::min(1.0, std::max(0.0, (p.x - 4.0) / 2.0)); };
  RayHit hit = FirstHit(a, b, 0.0, 1.0, 0.013, 0.25, ramp);
  Check(hit.Hit && std::abs(hit.T - 0.45) < 1e-12, "ramp crossing at t = 0.45");
  std::cout << "ramp crossing t = " << hit.T << "\n";

  // The sub-interval [t1, t2] is honoured: starting past the ramp, the first
  // sample is already above the threshold and is the hit.
  hit = FirstHit(a, b, 0.7, 1.0, 0.05, 0.25, ramp);
  Check(hit.Hit && hit.T == 0.7, "a first sample above the threshold is the hit");

  // Ending before the ramp: no hit. A threshold of 1 is never exceeded.
  Check(!FirstHit(a, b, 0.0, 0.3, 0.01, 0.25, ramp).Hit, "no hit before the ramp");
  Check(!FirstHit(a, b, 0.0, 1.0, 0.01, 1.0, ramp).Hit, "opacity never above 1");

  // Degenerate input: no hit, no endless loop.
  Check(!FirstHit(a, b, 0.0, 1.0, 0.0, 0.25, ramp).Hit, "zero step");
  Check(!FirstHit(a, b, 0.0, 1.0, -1.0, 0.25, ramp).Hit, "negative step");
  // An infinite step samples the interval's ends (it gave NaN before
  // PeelMathFuzz found it).
  hit = FirstHit(a, b, 0.0, 1.0, INFINITY, 0.25, ramp);
  Check(hit.Hit && hit.T >= 0.0 && hit.T <= 1.0, "infinite step: a finite hit in [t0, t1]");
  Check(!FirstHit(a, b, 1.0, 0.0, 0.1, 0.25, ramp).Hit, "empty interval");
  Check(!FirstHit(a, b, 0.0, std::nan(""), 0.1, 0.25, ramp).Hit, "NaN interval");
  // A tiny step is coarsened to maxSamples steps that still reach t1.
  int samples = 0;
  double last = -1.0;
  auto counting = [&samples, &last](const glm::dvec3& p)
  {
    ++samples;
    last = p.x;
    return 0.0;
  };
  FirstHit(a, b, 0.0, 1.0, 1e-12, 0.5, counting, 1000);
  Check(samples == 1001 && std::abs(last - 10.0) < 1e-9, "maxSamples steps cover the interval");

  // The maximum along the ray: a peak at x = 7 (t = 0.7) found on the
  // sample lattice; samples that take no part (x < 2, "empty") are never
  // the maximum even where their value would be larger; the first of equal
  // maxima wins; no part taken, no hit.
  auto peak = [](const glm::dvec3& p, double& v)
  {
    v = p.x < 2.0 ? 100.0 : 10.0 - std::abs(p.x - 7.0);
    return p.x >= 2.0;
  };
  hit = MaximumAlong(a, b, 0.0, 1.0, 0.01, peak);
  Check(hit.Hit && std::abs(hit.T - 0.7) < 1e-9, "the maximum at t = 0.7, empty samples left out");
  auto plateau = [](const glm::dvec3& p, double& v)
  {
    v = p.x > 3.5 && p.x < 8.5 ? 5.0 : 1.0;
    return true;
  };
  hit = MaximumAlong(a, b, 0.0, 1.0, 0.1, plateau);
  Check(hit.Hit && std::abs(hit.T - 0.4) < 1e-9, "the first of equal maxima");
  auto none = [](const glm::dvec3&, double& v)
  {
    v = 1.0;
    return false;
  };
  Check(!MaximumAlong(a, b, 0.0, 1.0, 0.1, none).Hit, "no sample takes part: no hit");
  Check(!MaximumAlong(a, b, 0.0, 1.0, 0.0, peak).Hit, "zero step: no hit");
  Check(!MaximumAlong(a, b, 1.0, 0.0, 0.1, peak).Hit, "empty interval: no hit");

  // The outward normal of f(p) = g . p is -g / |g|, exactly for central
  // differences; with anisotropic steps too.
  const glm::dvec3 g(3.0, -4.0, 12.0);
  auto linear = [&g](const glm::dvec3& p) { return glm::dot(g, p); };
  glm::dvec3 normal(0.0);
  Check(OutwardNormal(glm::dvec3(1.0, 2.0, 3.0), glm::dvec3(1.0, 0.5, 2.0), linear, normal),
    "linear function has a normal");
  Check(glm::length(normal + g / 13.0) < 1e-12, "normal of a linear function is -g/|g|");

  // A constant has none; the normal is left as it was.
  const glm::dvec3 before(0.0, 0.0, 1.0);
  normal = before;
  auto constant = [](const glm::dvec3&) { return 7.0; };
  Check(!OutwardNormal(glm::dvec3(0.0), glm::dvec3(1.0), constant, normal) && normal == before,
    "a constant has no normal");
  auto notANumber = [](const glm::dvec3&) { return std::nan(""); };
  Check(!OutwardNormal(glm::dvec3(0.0), glm::dvec3(1.0), notANumber, normal) && normal == before,
    "a NaN gradient has no normal");
  // ClipToBox: the box [0, 2]^3 on the line from (-1, 1, 1) to (3, 1, 1)
  // is t in [0.25, 0.75]; a line beside it misses; one along a face's plane
  // inside the box keeps its interval.
  const double cube[6] = { 0, 2, 0, 2, 0, 2 };
  double t1 = 0.0, t2 = 1.0;
  Check(ClipToBox(glm::dvec3(-1, 1, 1), glm::dvec3(3, 1, 1), cube, t1, t2) &&
      std::abs(t1 - 0.25) < 1e-15 && std::abs(t2 - 0.75) < 1e-15,
    "ClipToBox: entry and exit");
  t1 = 0.0;
  t2 = 1.0;
  Check(!ClipToBox(glm::dvec3(-1, 3, 1), glm::dvec3(3, 3, 1), cube, t1, t2),
    "ClipToBox: a line beside the box misses");
  t1 = 0.4;
  t2 = 0.6;
  Check(
    ClipToBox(glm::dvec3(-1, 1, 1), glm::dvec3(3, 1, 1), cube, t1, t2) && t1 == 0.4 && t2 == 0.6,
    "ClipToBox: an interval inside the box is kept");
  return peeltest::Result();
}
