/**
 * @file vtkPeelPickMath.h
 * @brief VTK-free ray casting for picking on a peeled volume: the first hit,
 * or the maximum under maximum intensity projection
 * (docs/DESIGN.md §3.4.4: the clicked surface point and its outward normal), with
 * GLM.
 *
 * The sampling function and the opacity are callbacks, so that a pick uses
 * exactly the rules the renderer uses (vtkPeelSamplingRules.h and the
 * transfer functions) and hits what is visible: the opening's floor or the
 * flap, not the material that was peeled away.
 */

#ifndef vtkPeelPickMath_h
#define vtkPeelPickMath_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace vtkPeelMath
{

/// Where a ray first crosses an opacity threshold.
struct RayHit
{
  bool Hit = false;
  double T = 0.0; ///< the line parameter of the crossing
};

/**
 * Clips the line a + t (b - a), t in [t1, t2], to the axis-aligned box
 * bounds (xmin, xmax, ymin, ymax, zmin, zmax); false when it misses.
 */
inline bool ClipToBox(
  const glm::dvec3& a, const glm::dvec3& b, const double bounds[6], double& t1, double& t2)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double d = b[axis] - a[axis];
    const double lo = bounds[2 * axis], hi = bounds[2 * axis + 1];
    if (d == 0.0)
    {
      if (a[axis] < lo || a[axis] > hi)
      {
        return false;
      }
      continue;
    }
    double s1 = (lo - a[axis]) / d, s2 = (hi - a[axis]) / d;
    if (s1 > s2)
    {
      std::swap(s1, s2);
    }
    t1 = std::max(t1, s1);
    t2 = std::min(t2, s2);
  }
  return t1 <= t2;
}

/**
 * The sample steps of a ray on [t0, t1] every dt, as FirstHit and
 * MaximumAlong take them: false for an unusable interval or step; a step
 * longer than the interval (an infinite one included) takes its ends, and
 * where dt would take more than maxSamples steps, the steps grow so that
 * maxSamples of them still cover [t0, t1]. Sample i (0 to n) is at
 * min(t0 + i dt, t1).
 */
inline bool RaySteps(double t0, double t1, double& dt, long maxSamples, long& n)
{
  if (!(dt > 0.0) || !(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1))
  {
    return false;
  }
  if (!(dt <= t1 - t0))
  {
    dt = t1 > t0 ? t1 - t0 : 1.0;
  }
  maxSamples = std::max(maxSamples, 1L);
  if ((t1 - t0) / dt > double(maxSamples))
  {
    dt = (t1 - t0) / double(maxSamples);
  }
  n = static_cast<long>(std::ceil((t1 - t0) / dt));
  return true;
}

/**
 * The first crossing of threshold by opacity(p) along p(t) = a + t (b - a),
 * t in [t0, t1], sampled every dt. As vtkVolumePicker does, the crossing is
 * interpolated linearly between the last sample at or below the threshold
 * and the first above it (t0 itself when the first sample is above).
 * Samples as RaySteps says.
 */
template <typename Opacity>
RayHit FirstHit(const glm::dvec3& a, const glm::dvec3& b, double t0, double t1, double dt,
  double threshold, const Opacity& opacity, long maxSamples = 1L << 22)
{
  RayHit hit;
  long n = 0;
  if (!RaySteps(t0, t1, dt, maxSamples, n))
  {
    return hit;
  }
  double lastT = t0;
  double lastOpacity = 0.0;
  for (long i = 0; i <= n; ++i)
  {
    const double t = std::min(t0 + i * dt, t1);
    const double o = opacity(a + t * (b - a));
    if (o > threshold)
    {
      hit.Hit = true;
      hit.T = i == 0 ? t : lastT + (t - lastT) * (threshold - lastOpacity) / (o - lastOpacity);
      return hit;
    }
    lastT = t;
    lastOpacity = o;
  }
  return hit;
}

/**
 * Where value(p) is largest along p(t) = a + t (b - a), t in [t0, t1],
 * sampled every dt as FirstHit samples: what a maximum intensity projection
 * shows. value returns false for a sample that takes no part (empty space),
 * else sets v. The first of equal maxima wins (the one nearest a). No hit
 * where no sample takes part.
 */
template <typename Value>
RayHit MaximumAlong(const glm::dvec3& a, const glm::dvec3& b, double t0, double t1, double dt,
  const Value& value, long maxSamples = 1L << 22)
{
  RayHit hit;
  long n = 0;
  if (!RaySteps(t0, t1, dt, maxSamples, n))
  {
    return hit;
  }
  double best = 0.0;
  for (long i = 0; i <= n; ++i)
  {
    const double t = std::min(t0 + i * dt, t1);
    double v = 0.0;
    if (value(a + t * (b - a), v) && std::isfinite(v) && (!hit.Hit || v > best))
    {
      hit.Hit = true;
      hit.T = t;
      best = v;
    }
  }
  return hit;
}

/**
 * The outward surface normal -grad f / |grad f| at p, by central
 * differences of sample() with the steps h (one voxel per axis). False, and
 * normal untouched, where the gradient is zero or not finite.
 */
template <typename Sample>
bool OutwardNormal(
  const glm::dvec3& p, const glm::dvec3& h, const Sample& sample, glm::dvec3& normal)
{
  glm::dvec3 g(0.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    glm::dvec3 e(0.0);
    e[axis] = h[axis];
    g[axis] = (sample(p + e) - sample(p - e)) / (2.0 * h[axis]);
  }
  const double length = glm::length(g);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  normal = -g / length;
  return true;
}

} // namespace vtkPeelMath

#endif
// VTK-HeaderTest-Exclude: vtkPeelPickMath.h
