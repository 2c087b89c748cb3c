/**
 * @file vtkPeelMath.h
 * @brief VTK-free math of the rigid peel (docs/DESIGN.md §3.2), written with GLM so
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
 * the CPU deformation and the unit tests. The template-aware sampling rules
 * built on it (the CPU twin of the shader) are in vtkPeelSamplingRules.h.
 */

#ifndef vtkPeelMath_h
#define vtkPeelMath_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cfloat>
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
  if (std::isfinite(quarter) && quarter == nearest)
  {
    // ((k mod 4) + 4) mod 4 selects one of the four exact quadrant values
    // (fmod in double: any multiple of 90, however large, without overflow).
    const int k = (static_cast<int>(std::fmod(nearest, 4.0)) + 4) % 4;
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

/// Region of template point u' given its source s (docs/DESIGN.md §3.2).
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
 * The template's sample at template point u' whose source is s: D = s - u'
 * and the region (region 3 reported as 1 with thesisRegions).
 */
template <typename T>
TemplateSample<T> SampleFromSource(
  const glm::tvec3<T>& target, const glm::tvec3<T>& source, bool thesisRegions)
{
  TemplateSample<T> sample;
  sample.Displacement = source - target;
  sample.Area = Classify(target, source);
  if (thesisRegions && sample.Area == FlapOver)
  {
    sample.Area = Flap;
  }
  return sample;
}

/**
 * Evaluates the rigid peel template at template point u'. With thesisRegions
 * region 3 is reported as 1, as in the thesis's Algorithm 1.
 */
template <typename T>
TemplateSample<T> EvaluateRigidPeel(
  const glm::tvec3<T>& target, const PeelAngle<T>& angle, bool thesisRegions)
{
  return SampleFromSource(target, InverseRotateAboutHinge(target, angle), thesisRegions);
}

/**
 * The curling peel (docs/DESIGN.md §3.2.2): the flap bends progressively from the
 * hinge like skin instead of turning as a rigid plate. Of the angle phi
 * (radians), the part c phi (c the curl fraction, in (0, 1]) bends the flap
 * along its length and the rest turns it about the hinge as the rigid peel
 * does, so that the tip turns by phi as the rigid flap's does.
 *
 * Bending, in the flap's x-z plane (y is kept): with kappa = c phi and
 * R = 1 / kappa, the flap point (x, z) goes to
 *
 *   C + rho (sin theta, -cos theta),  C = (0, R), theta = kappa x,
 *   rho = R exp(-kappa z):
 *
 * the cut (z = 0) rolls onto the circle of radius R about C keeping its
 * length (a sheet bent without stretching), each layer above it onto a
 * smaller circle, closer to the centre, so that no two layers meet however
 * thick the flap (a plate bent linearly, rho = R - z, folds where z > R).
 * The map is the complex exponential, conformal, with the closed-form
 * inverse below; kappa -> 0 gives the identity.
 */
struct CurlParameters
{
  double Kappa = 0.0;     // c phi: the bending part of the angle
  PeelAngle<double> Turn; // (1 - c) phi: the rigid part, about the hinge
};

inline CurlParameters MakeCurl(double degrees, double fraction)
{
  CurlParameters curl;
  const double phi = degrees * (3.14159265358979323846 / 180.0);
  curl.Kappa = fraction * phi;
  curl.Turn = AngleFromDegrees<double>((1.0 - fraction) * degrees);
  return curl;
}

/// The curl's forward map of a flap point (where the flap carries it).
inline glm::dvec3 CurlFlap(const glm::dvec3& s, const CurlParameters& curl)
{
  const double k = curl.Kappa;
  glm::dvec3 bent = s;
  if (k > 0.0)
  {
    // Written without cancellation for small kappa: x' = e^(-kz) sin(kx) / k,
    // z' = (1 - e^(-kz) cos(kx)) / k.
    const double theta = k * s.x;
    const double decay = std::exp(-k * s.z);
    const double half = std::sin(0.5 * theta);
    bent.x = decay * std::sin(theta) / k;
    bent.z = (-std::expm1(-k * s.z) * std::cos(theta) + 2.0 * half * half) / k;
  }
  return RotateAboutHinge(bent, curl.Turn);
}

/**
 * The source of template point u under the curl: the inverse of CurlFlap
 * wherever that is the flap's, and a continuous extension elsewhere, so
 * that D = s - u is smooth for trilinear interpolation: the angle about C
 * is measured with its branch cut in the middle of the angles the flap
 * never reaches, where the source is lifted above the flap (z >= 2) on both
 * sides of the cut, and the source's height is held at 3 near the centre C
 * (the logarithm's singularity); both lie outside the flap F.
 */
inline glm::dvec3 CurlSource(const glm::dvec3& u, const CurlParameters& curl)
{
  const glm::dvec3 q = InverseRotateAboutHinge(u, curl.Turn);
  const double k = curl.Kappa;
  if (!(k > 0.0))
  {
    return q;
  }
  const double pi = 3.14159265358979323846;
  // The point relative to C, scaled by kappa: (k q.x, 1 - k q.z) = k rho
  // (sin theta, cos theta).
  const double a = k * q.x, c = -k * q.z, b = 1.0 + c;
  double theta = std::atan2(a, b);
  const double cut = pi + 0.5 * k; // between the flap's angles [0, k] and 2 pi
  theta = theta < cut - 2.0 * pi ? theta + 2.0 * pi : theta;
  // -log(k rho) / k, as -log1p(k rho^2 k - 1) / 2k without cancellation.
  const double kr2m1 = a * a + c * c + 2.0 * c; // (k rho)^2 - 1, without cancellation
  double z = kr2m1 > -1.0 ? -0.5 * std::log1p(kr2m1) / k : 3.0;
  z = std::min(z, 3.0);
  // Lift the source near the branch cut, smoothly: weight 1 at the cut, 0
  // from half-way to the flap's angles on.
  const double gap = cut - k; // angular distance from the flap to the cut
  const double toCut = std::min(cut - theta, theta - (cut - 2.0 * pi));
  const double t = std::max(0.0, 1.0 - toCut / (0.5 * gap));
  const double w = t * t * (3.0 - 2.0 * t);
  z = (1.0 - w) * z + w * std::max(z, 2.0);
  return glm::dvec3(theta / k, q.y, z);
}

/**
 * Evaluates the curling template at template point u' (docs/DESIGN.md §3.2's
 * regions with s = CurlSource(u')).
 */
inline TemplateSample<double> EvaluateCurlPeel(
  const glm::dvec3& target, const CurlParameters& curl, bool thesisRegions)
{
  return SampleFromSource(target, CurlSource(target, curl), thesisRegions);
}

/**
 * The view-dependent frame of an explore-mode peel (docs/DESIGN.md §3.4.1).
 * surfacePoint p0 and outward unit normal n are in data space, viewVector is
 * the unit vector from p0 toward the eye (parallel projection: minus the
 * direction of projection), depth d puts the cut plane below the surface,
 * halfExtents scale the template axes. previousX is the x axis of the last
 * frame (or zero): it is kept, re-projected, when the view runs along the
 * normal so that the peel never flips.
 *
 * Returns M, the template-to-data matrix: columns sx*x, sy*y, sz*z and the
 * centre c = p0 - d*n, with x = t/|t|, t = v - (v.n)n, z = n, y = z cross x.
 */
inline glm::dmat4 ViewDependentFrame(const glm::dvec3& surfacePoint, const glm::dvec3& normal,
  double depth, const glm::dvec3& halfExtents, const glm::dvec3& viewVector,
  const glm::dvec3& previousX, glm::dvec3* xAxisOut = nullptr)
{
  const glm::dvec3 z = glm::normalize(normal);
  // Below this |t| the view is taken to run along the normal.
  const double parallelTolerance = 1e-6;
  // The view as a unit vector, so that the tolerance below does not depend
  // on the length the caller passes (scaled first: no square overflows).
  const double viewScale =
    std::max(std::abs(viewVector.x), std::max(std::abs(viewVector.y), std::abs(viewVector.z)));
  const glm::dvec3 view = (viewScale > 0.0 && std::isfinite(viewScale))
    ? glm::normalize(viewVector / viewScale)
    : viewVector;
  glm::dvec3 t = view - glm::dot(view, z) * z;
  if (!(glm::length(t) > parallelTolerance))
  {
    // The previous axis scaled by its largest component, so that no square
    // overflows whatever its length (a unit vector is left as it is).
    const double scale =
      std::max(std::abs(previousX.x), std::max(std::abs(previousX.y), std::abs(previousX.z)));
    const glm::dvec3 previous =
      (scale > 1.0 && std::isfinite(scale)) ? previousX / scale : previousX;
    t = previous - glm::dot(previous, z) * z;
  }
  if (!(glm::length(t) > parallelTolerance))
  {
    // No usable history: any direction perpendicular to the normal, chosen
    // from the coordinate axis least aligned with it.
    const glm::dvec3 a = glm::abs(z);
    const glm::dvec3 e = (a.x <= a.y && a.x <= a.z)
      ? glm::dvec3(1, 0, 0)
      : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
    t = e - glm::dot(e, z) * z;
  }
  // Project once more: where t is short (a view close to the normal) the
  // first projection's rounding leaves a part along z that is no longer
  // small next to t.
  t -= glm::dot(t, z) * z;
  const glm::dvec3 x = glm::normalize(t);
  const glm::dvec3 y = glm::cross(z, x);
  if (xAxisOut)
  {
    *xAxisOut = x;
  }
  const glm::dvec3 c = surfacePoint - depth * z;
  return glm::dmat4(glm::dvec4(halfExtents.x * x, 0.0), glm::dvec4(halfExtents.y * y, 0.0),
    glm::dvec4(halfExtents.z * z, 0.0), glm::dvec4(c, 1.0));
}

/**
 * The screen-aligned frame of a presentation-mode peel (docs/DESIGN.md §3.4.3):
 * z = the unit view vector (toward the eye), x = the camera's right vector
 * projected onto the plane normal to z, y = z cross x, centre
 * c = p0 - d*z, so that the peel bends the same way on screen from every
 * view. It is the view-dependent frame with the view vector as the normal
 * and the right vector as the direction to keep (previousX where right runs
 * along the view).
 */
inline glm::dmat4 ScreenAlignedFrame(const glm::dvec3& surfacePoint, double depth,
  const glm::dvec3& halfExtents, const glm::dvec3& viewVector, const glm::dvec3& rightVector,
  const glm::dvec3& previousX, glm::dvec3* xAxisOut = nullptr)
{
  return ViewDependentFrame(
    surfacePoint, viewVector, depth, halfExtents, rightVector, previousX, xAxisOut);
}

/**
 * A template matrix from a box given as ParaView's box widget gives it
 * (vtkPVTransform's convention): the unit box [0, 1]^3 scaled by scale,
 * rotated by rotation (degrees: about z, then x, then y, as vtkProp3D) and
 * moved to position. The template box [-1, 1]^3 then lies on that box.
 */
inline glm::dmat4 BoxFrame(
  const glm::dvec3& position, const glm::dvec3& rotationDegrees, const glm::dvec3& scale)
{
  auto rotation = [](int axis, double degrees)
  {
    const PeelAngle<double> a = AngleFromDegrees<double>(degrees);
    glm::dmat4 r(1.0);
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    r[i][i] = a.Cos;
    r[j][j] = a.Cos;
    r[i][j] = a.Sin;
    r[j][i] = -a.Sin;
    return r;
  };
  glm::dmat4 t(1.0);
  t[3] = glm::dvec4(position, 1.0);
  glm::dmat4 s(1.0);
  s[0][0] = scale.x;
  s[1][1] = scale.y;
  s[2][2] = scale.z;
  // [-1, 1]^3 onto [0, 1]^3.
  glm::dmat4 unit(0.5);
  unit[3] = glm::dvec4(0.5, 0.5, 0.5, 1.0);
  return t * rotation(2, rotationDegrees.z) * rotation(0, rotationDegrees.x) *
    rotation(1, rotationDegrees.y) * s * unit;
}

/// True when the last row of the matrix is (0, 0, 0, 1): an affine map.
inline bool IsAffine(const glm::dmat4& m)
{
  return m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0;
}

/// True when every entry of the matrix is finite, it is affine and its 3x3
/// part is invertible (a usable template matrix).
inline bool IsUsableTemplateMatrix(const glm::dmat4& m)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        return false;
      }
    }
  }
  if (!IsAffine(m))
  {
    return false;
  }
  const glm::dmat3 a(m);
  const double scale = glm::length(a[0]) * glm::length(a[1]) * glm::length(a[2]);
  const double det = glm::determinant(a);
  return scale > 0.0 && std::isfinite(scale) && std::abs(det) > 1e-12 * scale;
}

/**
 * The rigid peel's map in data space, M R_phi M^-1: where the flap carries a
 * point of the volume (M the template-to-data matrix).
 */
inline glm::dmat4 FlapMotion(const glm::dmat4& templateToData, const PeelAngle<double>& a)
{
  glm::dmat4 r(1.0);
  r[0] = glm::dvec4(a.Cos, 0.0, a.Sin, 0.0);
  r[2] = glm::dvec4(-a.Sin, 0.0, a.Cos, 0.0);
  return templateToData * r * glm::inverse(templateToData);
}

/**
 * Where a curling flap can carry the material of a region given by its
 * template-space bounds [lo, hi]: inside the box, no farther from the hinge
 * (the template y axis) than the region's flap points lie, over the
 * region's extent along y. The curl never moves a point away from the
 * hinge: |(x', z')|^2 = (1 + e^(-2kz) - 2 e^(-kz) cos kx) / k^2 <=
 * ((1 - e^(-kz)) / k)^2 + e^(-kz) x^2 <= x^2 + z^2, and the rigid turn
 * keeps the distance. Returns false (nothing carried) when the region
 * holds no flap point.
 */
inline bool CurlCarryBounds(
  const glm::dvec3& lo, const glm::dvec3& hi, glm::dvec3& carriedLo, glm::dvec3& carriedHi)
{
  // The flap F: 0 < x <= 1, 0 < z <= 1, |y| <= 1.
  const glm::dvec3 flapLo = glm::max(lo, glm::dvec3(0.0, -1.0, 0.0));
  const glm::dvec3 flapHi = glm::min(hi, glm::dvec3(1.0));
  if (!(flapLo.x <= flapHi.x && flapLo.y <= flapHi.y && flapLo.z <= flapHi.z))
  {
    return false;
  }
  // The farthest flap point from the hinge has the largest x and z.
  const double r = std::min(std::sqrt(flapHi.x * flapHi.x + flapHi.z * flapHi.z), 1.0);
  carriedLo = glm::dvec3(-r, flapLo.y, -r);
  carriedHi = glm::dvec3(r, flapHi.y, r);
  return true;
}

/// Unites into bounds the axis-aligned box around box [lo, hi]'s corners
/// moved by m.
inline void UniteMovedBox(
  const glm::dmat4& m, const glm::dvec3& lo, const glm::dvec3& hi, double bounds[6])
{
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 p(
      (corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z, 1.0);
    const glm::dvec4 q = m * p;
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], q[axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], q[axis]);
    }
  }
}

/**
 * vtkPeel::GetPeeledBounds for template matrix m (template -> the frame the
 * volume bounds are given in): the volume's bounds united with the part of
 * the template box the flap can carry the volume's material into. A
 * curling flap carries material no farther from the hinge than it lies
 * (CurlCarryBounds); a rigid one moves the volume by FlapMotion, and the
 * box's part outside the moved volume stays empty. Without a usable
 * matrix: the volume's bounds.
 */
inline void PeeledBounds(const glm::dmat4& m, bool rigid, const PeelAngle<double>& angle,
  const double volumeBounds[6], double bounds[6])
{
  std::copy(volumeBounds, volumeBounds + 6, bounds);
  if (!IsUsableTemplateMatrix(m))
  {
    return;
  }
  const glm::dvec3 volumeLo(volumeBounds[0], volumeBounds[2], volumeBounds[4]);
  const glm::dvec3 volumeHi(volumeBounds[1], volumeBounds[3], volumeBounds[5]);
  const double none[6] = { DBL_MAX, -DBL_MAX, DBL_MAX, -DBL_MAX, DBL_MAX, -DBL_MAX };
  double box[6];
  std::copy(none, none + 6, box);
  if (!rigid)
  {
    double lo[6];
    std::copy(none, none + 6, lo);
    UniteMovedBox(glm::inverse(m), volumeLo, volumeHi, lo);
    glm::dvec3 carriedLo, carriedHi;
    if (!CurlCarryBounds(
          glm::dvec3(lo[0], lo[2], lo[4]), glm::dvec3(lo[1], lo[3], lo[5]), carriedLo, carriedHi))
    {
      return;
    }
    UniteMovedBox(m, carriedLo, carriedHi, box);
    for (int axis = 0; axis < 3; ++axis)
    {
      if (std::isfinite(box[2 * axis]) && std::isfinite(box[2 * axis + 1]))
      {
        bounds[2 * axis] = std::min(bounds[2 * axis], box[2 * axis]);
        bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], box[2 * axis + 1]);
      }
    }
    return;
  }
  UniteMovedBox(m, glm::dvec3(-1.0), glm::dvec3(1.0), box);
  double moved[6];
  std::copy(none, none + 6, moved);
  UniteMovedBox(FlapMotion(m, angle), volumeLo, volumeHi, moved);
  for (int axis = 0; axis < 3; ++axis)
  {
    const double lo = std::max(box[2 * axis], moved[2 * axis]);
    const double hi = std::min(box[2 * axis + 1], moved[2 * axis + 1]);
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi))
    {
      return; // the flap moves nothing of the volume into the box
    }
    box[2 * axis] = lo;
    box[2 * axis + 1] = hi;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = std::min(bounds[2 * axis], box[2 * axis]);
    bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], box[2 * axis + 1]);
  }
}

/**
 * A point-centred template grid of n points per axis spanning [-1, 1]:
 * continuous grid index of template point u (0 at -1, n-1 at +1).
 */
template <typename T>
glm::tvec3<T> TemplateGridIndex(const glm::tvec3<T>& u, const glm::ivec3& n)
{
  return (u + T(1)) * T(0.5) * (glm::tvec3<T>(n) - T(1));
}

} // namespace vtkPeelMath

#endif
// VTK-HeaderTest-Exclude: vtkPeelMath.h
