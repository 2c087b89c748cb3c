/**
 * @file vtkPeelReachMath.h
 * @brief VTK-free math of the gradient rule's reach (docs/DESIGN.md
 * §4.4): how far a sample's central differences can carry it
 * through the peels, and the matrices that take a gradient through a peel.
 *
 * The GPU's fast gradient (the stock central differences, transformed by
 * the source map's Jacobian) holds only where every neighbour a difference
 * fetches lies in the sample's own region. The shader tests that with a
 * distance to the nearest region boundary against a per-peel reach, which
 * this header computes on the CPU once per render:
 *
 *  - the reach of peel k (template units, max norm): one voxel along each
 *    axis, carried to the peel through the peels above it (those applied
 *    before k is met; every subset of their motions is bounded, since each
 *    may or may not have displaced the neighbour), plus half a template
 *    texel for the binary template (so that the nearest-point region of
 *    every neighbour equals the exact one), times sqrt(2) because regions
 *    also test the source s = R^-1 u and the rotation about the hinge can
 *    stretch a max-norm offset by that much;
 *  - the feature reach of peel k: the L1 norm in voxels of the same steps,
 *    at the point and at its source (a feature's distance in voxels changes
 *    by at most that);
 *  - R^-1 and J^T, J = M R^-1 M^-1 the source map's Jacobian in data space
 *    (the ray caster's gradients live in data space).
 *
 * Matrices here are written row by row as the text above reads them:
 * Rows3 holds m[row][column]. This header has no VTK dependency and is unit
 * tested (TestPeelReachMath).
 */

#ifndef vtkPeelReachMath_h
#define vtkPeelReachMath_h

#include "vtkPeelMath.h" // For AngleFromDegrees

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace vtkPeelMath
{
/// A 3x3 matrix by rows: m[row][column].
using Rows3 = std::array<std::array<double, 3>, 3>;

inline Rows3 IdentityRows3()
{
  return Rows3{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
}

inline Rows3 MultiplyRows3(const Rows3& a, const Rows3& b)
{
  Rows3 m{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      for (int i = 0; i < 3; ++i)
      {
        m[r][c] += a[r][i] * b[i][c];
      }
    }
  }
  return m;
}

/// The linear (upper-left 3x3) part of an affine matrix given by rows.
inline Rows3 LinearPart(const double m[4][4])
{
  Rows3 a{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a[r][c] = m[r][c];
    }
  }
  return a;
}

/// R_phi^-1 by rows: the inverse rotation about the hinge (template y).
inline Rows3 InverseHingeRotation(double degrees)
{
  const auto angle = AngleFromDegrees<double>(degrees);
  return Rows3{ { { angle.Cos, 0.0, angle.Sin }, { 0.0, 1.0, 0.0 },
    { -angle.Sin, 0.0, angle.Cos } } };
}

/// One peel as the gradient rule sees it.
struct ReachInput
{
  /// M and M^-1 (template <-> data space), linear parts.
  Rows3 TemplateToData = IdentityRows3();
  Rows3 DataToTemplate = IdentityRows3();
  double AngleDegrees = 0.0;
  /// A curling peel's source map is not linear: its samples never take the
  /// fast gradient, so its Jacobian is taken as the identity.
  bool Rigid = true;
  /// The template grid's points along each axis.
  glm::ivec3 Resolution = glm::ivec3(2);
};

/// What the shader receives for one peel.
struct Reach
{
  /// Reach of the gradient's fetches (template units, max norm).
  double Gradient = 0.0;
  /// Feature reach in voxels (L1), at the point and at its source.
  double FeatureHere = 0.0;
  double FeatureSource = 0.0;
  /// R^-1, and J^T (the transform of a gradient through the source map).
  Rows3 InverseRotation = IdentityRows3();
  Rows3 GradientTransform = IdentityRows3();
};

/// J = M R^-1 M^-1 of a peel (the identity for a curling one).
inline Rows3 SourceJacobian(const ReachInput& peel)
{
  if (!peel.Rigid)
  {
    return IdentityRows3();
  }
  return MultiplyRows3(MultiplyRows3(peel.TemplateToData, InverseHingeRotation(peel.AngleDegrees)),
    peel.DataToTemplate);
}

/**
 * The reaches of peels applied in order (peels[0] first), for a volume with
 * the given spacing. binaryTemplate: the regions are the template's nearest
 * grid point (template mode without smooth regions), which adds half a
 * texel. Values are capped at 1e6 (the shader's float).
 */
inline std::vector<Reach> ComputeReaches(
  const std::vector<ReachInput>& peels, const glm::dvec3& spacing, bool binaryTemplate)
{
  const int count = static_cast<int>(peels.size());
  std::vector<Rows3> jacobians(count);
  for (int k = 0; k < count; ++k)
  {
    jacobians[k] = SourceJacobian(peels[k]);
  }
  std::vector<Reach> reaches(count);
  for (int k = 0; k < count; ++k)
  {
    // The offsets at peel k are P d, P the product in order of a subset of
    // the motions of the peels above k (k+1 .. count-1).
    const int above = count - 1 - k;
    double voxel = 0.0, here = 0.0, there = 0.0;
    for (int subset = 0; subset < (1 << above); ++subset)
    {
      Rows3 product = IdentityRows3();
      for (int j = k + 1; j < count; ++j)
      {
        if (subset & (1 << (j - k - 1)))
        {
          product = MultiplyRows3(product, jacobians[j]);
        }
      }
      const Rows3 toTemplate = MultiplyRows3(peels[k].DataToTemplate, product);
      const Rows3 toSource = MultiplyRows3(jacobians[k], product);
      for (int axis = 0; axis < 3; ++axis)
      {
        double l1Here = 0.0, l1There = 0.0;
        for (int r = 0; r < 3; ++r)
        {
          voxel = std::max(voxel, std::abs(toTemplate[r][axis] * spacing[axis]));
          l1Here += std::abs(product[r][axis] * spacing[axis] / spacing[r]);
          l1There += std::abs(toSource[r][axis] * spacing[axis] / spacing[r]);
        }
        here = std::max(here, l1Here);
        there = std::max(there, l1There);
      }
    }
    double texel = 0.0;
    for (int axis = 0; binaryTemplate && axis < 3; ++axis)
    {
      texel = std::max(texel, 2.0 / (peels[k].Resolution[axis] - 1));
    }
    Reach& reach = reaches[k];
    reach.Gradient = std::min(std::sqrt(2.0) * (voxel + 0.5 * texel) + 1e-4, 1e6);
    // Beyond these (plus the 8-bit feature texture's rounding) the
    // neighbours lie on the sample's side of the feature's surface.
    reach.FeatureHere = std::min(here + 0.05, 1e6);
    reach.FeatureSource = std::min(there + 0.05, 1e6);
    reach.InverseRotation = InverseHingeRotation(peels[k].AngleDegrees);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        reach.GradientTransform[r][c] = jacobians[k][c][r];
      }
    }
  }
  return reaches;
}
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelReachMath.h
