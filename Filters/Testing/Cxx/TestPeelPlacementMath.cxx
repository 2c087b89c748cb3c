// vtkPeelPlacementMath.h (VTK-free): the presentation-mode box for a
// feature's first hits. A sphere of radius 5 at the origin seen by a
// parallel camera looking down -z (toward the eye +z, right +x), its first
// hits on a grid, and an outer surface at z = 20: the hinge must sit at the
// sphere's left extreme minus the margin, on the cut plane through the
// deepest first hit (the equator, z = 0), with y the projected half height
// and x = z = max(width, surface height) plus margins. A perspective eye
// turns z toward it. The distance-transform centre keeps the opening
// centred on the given point, which needs a wider box. No hits, or a right
// vector along the view, give no placement.
#include "PeelTestCheck.h"

#include "vtkPeelPlacementMath.h"

#include <cmath>
#include <string>
#include <vector>

namespace
{
using peeltest::Check;
using vtkPeelMath::ProjectionHit;

std::vector<ProjectionHit> SphereHits(double radius, double surface)
{
  std::vector<ProjectionHit> hits;
  for (int j = -20; j <= 20; ++j)
  {
    for (int i = -20; i <= 20; ++i)
    {
      const double x = 0.25 * i, y = 0.25 * j;
      const double r2 = radius * radius - x * x - y * y;
      if (r2 < 0.0)
      {
        continue;
      }
      ProjectionHit h;
      h.Screen = glm::dvec2(x, y);
      h.Feature = glm::dvec3(x, y, std::sqrt(r2));
      h.Surface = glm::dvec3(x, y, surface);
      hits.push_back(h);
    }
  }
  return hits;
}

bool Near(const glm::dvec3& a, const glm::dvec3& b, double tolerance)
{
  return glm::length(a - b) <= tolerance;
}
}

int TestPeelPlacementMath(int, char*[])
{
  const auto hits = SphereHits(5.0, 20.0);
  const glm::dvec3 up(0.0, 0.0, 1.0), right(1.0, 0.0, 0.0);
  auto parallel = [&](const glm::dvec3&) { return up; };
  const double margin = 0.5;
  const auto peel = vtkPeelMath::PlacePresentationPeel(hits, parallel, right, margin);
  Check(peel.Valid, "a placement for the sphere");
  Check(Near(peel.Z, up, 1e-12) && Near(peel.X, right, 1e-12) &&
      Near(peel.Y, glm::dvec3(0.0, 1.0, 0.0), 1e-12),
    "the frame: z toward the eye, x the camera's right");
  // The sphere's extremes on the grid are x, y = +-5; the deepest first hit
  // lies on the equator, z = 0.
  Check(Near(peel.Hinge, glm::dvec3(-5.0 - margin, 0.0, 0.0), 1e-9),
    "the hinge at the left extreme minus the margin, on the cut plane through the deepest hit");
  Check(std::abs(peel.HalfExtents.y - (5.0 + margin)) < 1e-9, "y: the projected half height");
  // Width 10 + 2 margins = 11; the surface 20 above the cut plane + margin.
  Check(std::abs(peel.SurfaceHeight - 20.0) < 1e-9, "the outer surface's height");
  Check(std::abs(peel.HalfExtents.x - 20.5) < 1e-9 && peel.HalfExtents.z == peel.HalfExtents.x,
    "x = z = max(width, surface height) plus the margin");
  Check(Near(peel.ExtremeCentre, glm::dvec3(0.0, 0.0, 0.0), 1e-9),
    "the thesis's centre: the mean of the four extreme first hits");

  // A shallow surface: the width decides.
  const auto shallow =
    vtkPeelMath::PlacePresentationPeel(SphereHits(5.0, 6.0), parallel, right, 0.0);
  Check(std::abs(shallow.HalfExtents.x - 10.0) < 1e-9, "a shallow feature: x = z = its width");

  // Every first hit inside the opening, under a perspective eye at 100 up.
  const glm::dvec3 eye(3.0, 1.0, 100.0);
  auto perspective = [&](const glm::dvec3& c) { return glm::normalize(eye - c); };
  const auto seen = vtkPeelMath::PlacePresentationPeel(hits, perspective, right, margin);
  bool inside = seen.Valid;
  for (const ProjectionHit& h : hits)
  {
    const glm::dvec3 d = h.Feature - seen.Hinge;
    const double a = glm::dot(d, seen.X), b = glm::dot(d, seen.Y), e = glm::dot(d, seen.Z);
    inside = inside && a >= 0.0 && a <= seen.HalfExtents.x && std::abs(b) <= seen.HalfExtents.y &&
      e >= -1e-9 && e <= seen.HalfExtents.z;
  }
  Check(inside, "perspective: every first hit lies in the opening (x in [0, sx], |y| <= sy)");
  Check(glm::length(glm::cross(seen.Z, glm::normalize(eye - seen.Hinge))) < 1e-3,
    "perspective: z points from the hinge at the eye");

  // The distance-transform centre, off the middle: the opening is centred
  // there and reaches the farthest hit on either side.
  const glm::dvec3 centre(2.0, 0.0, 0.0);
  const auto dt = vtkPeelMath::PlacePresentationPeel(hits, parallel, right, 0.0, &centre);
  Check(dt.Valid && Near(dt.Hinge, glm::dvec3(2.0 - 7.0, 0.0, 0.0), 1e-9),
    "distance-transform centre: the opening centred on it (half width 7 = 2 + 5)");
  const auto dtWide =
    vtkPeelMath::PlacePresentationPeel(SphereHits(5.0, 6.0), parallel, right, 0.0, &centre);
  Check(std::abs(dtWide.HalfExtents.x - 14.0) < 1e-9,
    "distance-transform centre: a wider box than the fitted one (14 against 10)");

  // No placement.
  Check(!vtkPeelMath::PlacePresentationPeel({}, parallel, right, margin).Valid, "no hits");
  Check(!vtkPeelMath::PlacePresentationPeel(hits, parallel, up, margin).Valid,
    "a right vector along the view");
  Check(
    !vtkPeelMath::PlacePresentationPeel(hits, parallel, right, -1.0).Valid, "a negative margin");
  return peeltest::Result();
}
