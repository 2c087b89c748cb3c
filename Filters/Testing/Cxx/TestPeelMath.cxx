// Unit tests of the VTK-free peel math (vtkPeelMath.h): exact trigonometry at
// quadrant angles, the hinge rotation and its inverse, and the region rules
// of docs/DESIGN.md §3.2 at hand-picked points.
#include "PeelTestCheck.h"
#include "vtkPeelMath.h"

#include <cmath>
#include <iostream>

namespace
{
using peeltest::Check;

bool Near(const glm::dvec3& a, const glm::dvec3& b, double tol)
{
  return glm::length(a - b) <= tol;
}
}

int TestPeelMath(int, char*[])
{
  using namespace vtkPeelMath;

  // Quadrant angles are exact; others match std::cos/std::sin.
  const auto a0 = AngleFromDegrees<double>(0.0);
  const auto a90 = AngleFromDegrees<double>(90.0);
  const auto a180 = AngleFromDegrees<double>(180.0);
  const auto a270 = AngleFromDegrees<double>(-90.0);
  Check(a0.Cos == 1.0 && a0.Sin == 0.0, "angle 0 is exact");
  Check(a90.Cos == 0.0 && a90.Sin == 1.0, "angle 90 is exact");
  Check(a180.Cos == -1.0 && a180.Sin == 0.0, "angle 180 is exact");
  Check(a270.Cos == 0.0 && a270.Sin == -1.0, "angle -90 is exact");
  const auto a30 = AngleFromDegrees<double>(30.0);
  Check(std::abs(a30.Cos - std::sqrt(3.0) / 2.0) < 1e-15 && std::abs(a30.Sin - 0.5) < 1e-15,
    "angle 30");
  const auto tiny = AngleFromDegrees<double>(1e-6);
  Check(tiny.Sin > 0.0 && tiny.Cos < 1.0 + 1e-16, "angle 1e-6 is not snapped");
  // A huge multiple of 90 degrees (found by PeelMathFuzz: the quadrant used
  // to overflow a long long) is still a quadrant; an infinite angle is NaN.
  const auto huge = AngleFromDegrees<double>(9e300);
  Check(std::abs(huge.Cos) + std::abs(huge.Sin) == 1.0, "9e300 degrees: an exact quadrant");
  Check(std::isnan(AngleFromDegrees<double>(INFINITY).Cos), "an infinite angle is NaN");

  // R_phi lifts the flap: at 90 degrees +x goes to +z, +z goes to -x.
  Check(Near(RotateAboutHinge(glm::dvec3(1, 0, 0), a90), glm::dvec3(0, 0, 1), 0.0),
    "R_90 (1,0,0) = (0,0,1)");
  Check(Near(RotateAboutHinge(glm::dvec3(0, 0, 1), a90), glm::dvec3(-1, 0, 0), 0.0),
    "R_90 (0,0,1) = (-1,0,0)");
  Check(Near(RotateAboutHinge(glm::dvec3(0.5, 0.3, 0.25), a180), glm::dvec3(-0.5, 0.3, -0.25), 0.0),
    "R_180 mirrors x and z");
  // The inverse undoes the rotation for a generic angle.
  const auto a37 = AngleFromDegrees<double>(37.0);
  const glm::dvec3 p(0.3, -0.7, 0.45);
  Check(Near(InverseRotateAboutHinge(RotateAboutHinge(p, a37), a37), p, 1e-15), "R^-1 R = I");
  // The hinge axis is fixed.
  Check(Near(RotateAboutHinge(glm::dvec3(0, 0.8, 0), a37), glm::dvec3(0, 0.8, 0), 0.0),
    "hinge is fixed");

  // Region tests.
  Check(InBox(glm::dvec3(1, -1, 1)), "box is closed");
  Check(!InBox(glm::dvec3(1.0000001, 0, 0)), "outside the box");
  Check(InFlap(glm::dvec3(0.5, 0.9, 0.5)), "flap interior");
  Check(!InFlap(glm::dvec3(0.0, 0.0, 0.5)), "hinge plane x = 0 is not flap");
  Check(!InFlap(glm::dvec3(0.5, 0.0, 0.0)), "cut plane z = 0 is not flap");
  Check(!InFlap(glm::dvec3(0.5, 1.5, 0.5)), "flap is bounded by the box");

  // The four regions at 90 degrees (s = (z, y, -x)).
  auto region = [&](double x, double y, double z, bool thesis = false)
  { return EvaluateRigidPeel(glm::dvec3(x, y, z), a90, thesis).Area; };
  Check(region(0.5, 0, 0.5) == Vacated, "90: (0.5,0,0.5) source (0.5,0,-0.5) -> vacated");
  Check(region(-0.5, 0, 0.5) == FlapOver, "90: (-0.5,0,0.5) source (0.5,0,0.5) -> flap over");
  Check(region(-0.5, 0, 0.5, true) == Flap, "thesis regions write 3 as 1");
  Check(region(0.5, 0, -0.5) == Untouched, "90: below the cut plane -> untouched");
  Check(region(-0.5, 0, -0.5) == Untouched, "90: source outside the flap -> untouched");
  // Flap material where the flap was needs a small angle.
  const auto a10 = AngleFromDegrees<double>(10.0);
  const auto flap = EvaluateRigidPeel(glm::dvec3(0.5, 0.2, 0.5), a10, false);
  Check(flap.Area == Flap, "10: flap interior stays flap");
  const glm::dvec3 source = glm::dvec3(0.5, 0.2, 0.5) + flap.Displacement;
  Check(Near(RotateAboutHinge(source, a10), glm::dvec3(0.5, 0.2, 0.5), 1e-15),
    "displacement points at the source");
  // Sources outside the box are never flap.
  Check(region(0.9, 0, 0.9) == Vacated, "90: (0.9,0,0.9) source (0.9,0,-0.9) -> vacated");
  Check(EvaluateRigidPeel(glm::dvec3(-0.95, 0, 0.95), AngleFromDegrees<double>(45.0), false).Area ==
      Untouched,
    "45: source outside the box -> untouched");

  // Zero angle: no displacement anywhere.
  const auto still = EvaluateRigidPeel(glm::dvec3(0.4, 0.1, 0.6), a0, false);
  Check(still.Displacement == glm::dvec3(0.0) && still.Area == Flap, "0: D = 0, flap stays");

  // The float instantiation (what the shader computes) agrees.
  const auto af = AngleFromDegrees<float>(37.0);
  const auto sf = EvaluateRigidPeel(glm::vec3(0.3f, -0.7f, 0.45f), af, false);
  const auto sd = EvaluateRigidPeel(glm::dvec3(0.3, -0.7, 0.45), a37, false);
  Check(sf.Area == sd.Area && glm::length(glm::dvec3(sf.Displacement) - sd.Displacement) < 1e-6,
    "float matches double");

  // The view-dependent frame (found by PeelMathFuzz): a very long previous
  // x axis used to overflow and give x = 0; a view close to the normal left
  // x off perpendicular to n.
  {
    const glm::dvec3 n(0.0, -828.0, 0.0);
    glm::dvec3 x(0.0);
    ViewDependentFrame(glm::dvec3(0.0), n, 1.0, glm::dvec3(1.0), glm::dvec3(0, 1, 0),
      glm::dvec3(0.0, 1e300, -2.0), &x);
    Check(std::abs(glm::length(x) - 1.0) < 1e-12 && std::abs(x.y) < 1e-12,
      "a long previous axis: a unit x perpendicular to n");
    const glm::dvec3 z = glm::normalize(glm::dvec3(0.3, 0.2, 0.9));
    const glm::dvec3 view = 1e6 * z + glm::dvec3(2e-6, 0.0, 0.0);
    ViewDependentFrame(glm::dvec3(0.0), z, 1.0, glm::dvec3(1.0), view, glm::dvec3(0.0), &x);
    Check(std::abs(glm::dot(x, z)) < 1e-12, "a view close to the normal: x perpendicular to n");
    // A short view vector 1.3e-5 rad off the normal: the tolerance applies
    // to the unit view, so x still turns toward the viewer.
    ViewDependentFrame(glm::dvec3(0.0), glm::dvec3(0, 0, 39.0), 1.0, glm::dvec3(1.0),
      glm::dvec3(0.0, 1e-7, 0.00784314), glm::dvec3(-1, 0, 0), &x);
    Check(x.y > 0.999, "a short view vector: x toward the viewer, not the previous axis");
  }
  return peeltest::Result();
}
