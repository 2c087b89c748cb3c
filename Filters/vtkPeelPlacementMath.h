/**
 * @file vtkPeelPlacementMath.h
 * @brief VTK-free placement of a presentation-mode peel that reveals a
 * feature (thesis §3.2.2, Alg. 4; docs/DESIGN.md §3.4.3), with GLM.
 *
 * The input is the feature's projection from the current view: for each
 * ray of a screen grid that meets the feature, its screen position, its
 * first hit of the feature and its first hit of the volume's outer surface
 * (thesis Alg. 4, cast by vtkPeelFeaturePlacement). The output is the
 * screen-aligned box: z toward the eye, x the camera's right projected
 * normal to z.
 *
 * Where the thesis centres the box on the feature, our template opens only
 * its +x half (the flap region u_x > 0, docs/DESIGN.md §3.2): the hinge (the box
 * centre) is therefore put at the feature's left extreme on screen and the
 * x half extent spans the feature's width, so that the opening covers it.
 * The cut plane runs through the deepest first hit, so that the opening
 * reaches every first hit; the x and z half extents are equal (thesis: the
 * flap is not distorted) and at least the height of the outer surface
 * above the cut plane on every feature ray, so that the flap reaches
 * through the surface. The thesis's centre, the mean of the four extreme
 * first hits (min and max screen x and y), starts the search; the
 * alternative centre (the distance transform's, thesis Fig. 3.9 to 3.11)
 * keeps the opening centred on a given point, which needs a larger box
 * where the feature is not convex.
 */

#ifndef vtkPeelPlacementMath_h
#define vtkPeelPlacementMath_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkPeelMath
{

/// One ray of the feature's projection (thesis Alg. 4) that met the feature.
struct ProjectionHit
{
  glm::dvec2 Screen = glm::dvec2(0.0);  ///< the ray's screen position (x right, y up)
  glm::dvec3 Feature = glm::dvec3(0.0); ///< its first hit of the feature (data space)
  glm::dvec3 Surface = glm::dvec3(0.0); ///< its first hit of the outer surface, before it
};

/// A presentation-mode peel: the screen-aligned box that reveals the feature.
struct PresentationPeel
{
  bool Valid = false;
  glm::dvec3 Hinge = glm::dvec3(0.0); ///< the box centre: the hinge's middle, on the cut plane
  glm::dvec3 X = glm::dvec3(1, 0, 0); ///< the camera's right, normal to Z
  glm::dvec3 Y = glm::dvec3(0, 1, 0);
  glm::dvec3 Z = glm::dvec3(0, 0, 1); ///< toward the eye
  glm::dvec3 HalfExtents = glm::dvec3(0.0);
  double SurfaceHeight = 0.0; ///< the outer surface's largest height above the cut plane
  glm::dvec3 ExtremeCentre = glm::dvec3(0.0); ///< the mean of the four extreme first hits
};

/**
 * Places the peel for the hits. toEye(c) is the unit vector from data point
 * c toward the eye (minus the direction of projection for a parallel
 * camera); right is the camera's right vector in data space; margin (data
 * units) is added on every side. With centre, the opening is centred on
 * that point (the distance-transform centre) instead of fitted to the
 * feature. Invalid without hits or with a right vector along the view.
 */
template <typename ToEye>
PresentationPeel PlacePresentationPeel(const std::vector<ProjectionHit>& hits, const ToEye& toEye,
  const glm::dvec3& right, double margin, const glm::dvec3* centre = nullptr)
{
  PresentationPeel peel;
  if (hits.empty() || !(margin >= 0.0))
  {
    return peel;
  }
  // The thesis's centre: the mean of the four extreme first hits.
  std::size_t extreme[4] = { 0, 0, 0, 0 }; // min x, max x, min y, max y
  for (std::size_t i = 1; i < hits.size(); ++i)
  {
    const glm::dvec2& s = hits[i].Screen;
    extreme[0] = s.x < hits[extreme[0]].Screen.x ? i : extreme[0];
    extreme[1] = s.x > hits[extreme[1]].Screen.x ? i : extreme[1];
    extreme[2] = s.y < hits[extreme[2]].Screen.y ? i : extreme[2];
    extreme[3] = s.y > hits[extreme[3]].Screen.y ? i : extreme[3];
  }
  peel.ExtremeCentre = glm::dvec3(0.0);
  for (std::size_t e : extreme)
  {
    peel.ExtremeCentre += 0.25 * hits[e].Feature;
  }

  // The frame at c, and the hits' ranges in it.
  struct Ranges
  {
    glm::dvec2 A = glm::dvec2(1e300, -1e300); // along x
    glm::dvec2 B = glm::dvec2(1e300, -1e300); // along y
    double Deepest = 1e300;                   // along z (toward the eye): the lowest first hit
  };
  auto frame = [&](const glm::dvec3& c) -> bool
  {
    const glm::dvec3 z = toEye(c);
    const glm::dvec3 t = right - glm::dot(right, z) * z;
    if (!(glm::length(t) > 1e-9) || !(glm::length(z) > 0.5))
    {
      return false;
    }
    peel.Z = z;
    peel.X = glm::normalize(t);
    peel.Y = glm::cross(z, peel.X);
    return true;
  };
  auto ranges = [&](const glm::dvec3& c)
  {
    Ranges r;
    for (const ProjectionHit& h : hits)
    {
      const glm::dvec3 d = h.Feature - c;
      const double a = glm::dot(d, peel.X), b = glm::dot(d, peel.Y), e = glm::dot(d, peel.Z);
      r.A = glm::dvec2(std::min(r.A.x, a), std::max(r.A.y, a));
      r.B = glm::dvec2(std::min(r.B.x, b), std::max(r.B.y, b));
      r.Deepest = std::min(r.Deepest, e);
    }
    return r;
  };

  glm::dvec3 c = centre ? *centre : peel.ExtremeCentre;
  if (!frame(c))
  {
    return peel;
  }
  glm::dvec3 size(0.0);
  if (centre)
  {
    // The opening centred on the given point: as wide as the farthest hit
    // on either side needs.
    const Ranges r = ranges(c);
    const double halfWidth = std::max(std::abs(r.A.x), std::abs(r.A.y)) + margin;
    size.x = 2.0 * halfWidth;
    size.y = std::max(std::abs(r.B.x), std::abs(r.B.y)) + margin;
    c += -halfWidth * peel.X + r.Deepest * peel.Z;
  }
  else
  {
    // The hinge at the feature's left extreme, the opening spanning its
    // width; the frame follows the hinge (perspective), so a few rounds.
    for (int round = 0; round < 4; ++round)
    {
      const Ranges r = ranges(c);
      size = glm::dvec3(r.A.y - r.A.x + 2.0 * margin, 0.5 * (r.B.y - r.B.x) + margin, 0.0);
      c += (r.A.x - margin) * peel.X + 0.5 * (r.B.x + r.B.y) * peel.Y + r.Deepest * peel.Z;
      if (!frame(c))
      {
        return peel;
      }
    }
  }
  // The flap must reach through the outer surface on every feature ray.
  double height = 0.0;
  for (const ProjectionHit& h : hits)
  {
    height = std::max(height, glm::dot(h.Surface - c, peel.Z));
  }
  size.z = height + margin;
  size.x = size.z = std::max(size.x, size.z);
  peel.Hinge = c;
  peel.HalfExtents = size;
  peel.SurfaceHeight = height;
  peel.Valid = std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && size.x > 0.0 &&
    size.y > 0.0 && std::isfinite(size.x) && std::isfinite(size.y);
  return peel;
}

} // namespace vtkPeelMath

#endif
// VTK-HeaderTest-Exclude: vtkPeelPlacementMath.h
