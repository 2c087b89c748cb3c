/**
 * @file vtkPeelMath.h
 * @brief VTK-free math of the rigid peel (DESIGN.md §3.2), written with GLM so
 * that it reads like the GLSL that mirrors it.
 *
 * Template space is u in [-1, 1]^3. The hinge is the template's y axis
 * (u_x = 0, u_z = 0), the cut plane is u_z = 0 with +z pointing out of the
 * object. The flap F = { u in the box : u_x > 0 and u_z > 0 } is lifted by a
 * rotation of phi about the hinge:
 *
 *   R_phi(x, y, z) = (x cos phi - z sin phi, y, x sin phi + z cos phi)
 *
 * For a template point u' the source point is s = R_phi^-1 u', the
 * displacement is D = s - u' (written everywhere, so that trilinear
 * interpolation of D is exact for the rigid peel) and the region A is:
 *
 *   s in F, u' in F     -> 1 (flap material where the flap was)
 *   s in F, u' not in F -> 3 (flap lying over untouched material)
 *   s not in F, u' in F -> 2 (vacated: the cut, empty)
 *   otherwise           -> 0 (untouched)
 *
 * This header has no VTK dependency; it is shared by vtkPeelTemplateSource,
 * the CPU deformation and the unit tests.
 */

#ifndef vtkPeelMath_h
#define vtkPeelMath_h

#include <glm/glm.hpp>

#include <cmath>

namespace vtkPeelMath
{

/// Region codes stored in the template's fourth component.
enum Region : int
{
  Untouched = 0,
  Flap = 1,
  Vacated = 2,
  FlapOver = 3
};

/// Sine and cosine of the peel angle, both in one place.
template <typename T>
struct PeelAngle
{
  T Cos = T(1);
  T Sin = T(0);
};

/**
 * Sine and cosine of an angle in degrees. Multiples of 90 degrees give exact
 * 0 and +/-1: at 90 degrees std::cos returns 6e-17, which would move grid
 * points that lie exactly on the cut plane into the flap.
 */
template <typename T>
PeelAngle<T> AngleFromDegrees(double degrees)
{
  PeelAngle<T> a;
  const double quarter = degrees / 90.0;
  const double nearest = std::round(quarter);
  if (quarter == nearest)
  {
    // ((k mod 4) + 4) mod 4 selects one of the four exact quadrant values.
    const long long k = ((static_cast<long long>(nearest) % 4) + 4) % 4;
    static const int cosTable[4] = { 1, 0, -1, 0 };
    static const int sinTable[4] = { 0, 1, 0, -1 };
    a.Cos = T(cosTable[k]);
    a.Sin = T(sinTable[k]);
    return a;
  }
  const double radians = degrees * (3.14159265358979323846 / 180.0);
  a.Cos = T(std::cos(radians));
  a.Sin = T(std::sin(radians));
  return a;
}

/// The closed template box |u_i| <= 1.
template <typename T>
bool InBox(const glm::tvec3<T>& u)
{
  return std::abs(u.x) <= T(1) && std::abs(u.y) <= T(1) && std::abs(u.z) <= T(1);
}

/// The flap region F: inside the box, u_x > 0 and u_z > 0 (open at the hinge).
template <typename T>
bool InFlap(const glm::tvec3<T>& u)
{
  return InBox(u) && u.x > T(0) && u.z > T(0);
}

/// R_phi: lifts the flap about the hinge (template y axis).
template <typename T>
glm::tvec3<T> RotateAboutHinge(const glm::tvec3<T>& u, const PeelAngle<T>& a)
{
  return glm::tvec3<T>(u.x * a.Cos - u.z * a.Sin, u.y, u.x * a.Sin + u.z * a.Cos);
}

/// R_phi^-1: the source of a template point.
template <typename T>
glm::tvec3<T> InverseRotateAboutHinge(const glm::tvec3<T>& u, const PeelAngle<T>& a)
{
  return glm::tvec3<T>(u.x * a.Cos + u.z * a.Sin, u.y, -u.x * a.Sin + u.z * a.Cos);
}

/// Region of template point u' given its source s (DESIGN.md §3.2).
template <typename T>
Region Classify(const glm::tvec3<T>& target, const glm::tvec3<T>& source)
{
  const bool sourceInFlap = InFlap(source);
  const bool targetInFlap = InFlap(target);
  if (sourceInFlap)
  {
    return targetInFlap ? Flap : FlapOver;
  }
  return targetInFlap ? Vacated : Untouched;
}

/// One sample of the rigid peel template: displacement D and region A.
template <typename T>
struct TemplateSample
{
  glm::tvec3<T> Displacement;
  Region Area;
};

/**
 * Evaluates the rigid peel template at template point u'. With thesisRegions
 * region 3 is reported as 1, as in the thesis's Algorithm 1.
 */
template <typename T>
TemplateSample<T> EvaluateRigidPeel(
  const glm::tvec3<T>& target, const PeelAngle<T>& angle, bool thesisRegions)
{
  const glm::tvec3<T> source = InverseRotateAboutHinge(target, angle);
  TemplateSample<T> sample;
  sample.Displacement = source - target;
  sample.Area = Classify(target, source);
  if (thesisRegions && sample.Area == FlapOver)
  {
    sample.Area = Flap;
  }
  return sample;
}

} // namespace vtkPeelMath

#endif
// VTK-HeaderTest-Exclude: vtkPeelMath.h
