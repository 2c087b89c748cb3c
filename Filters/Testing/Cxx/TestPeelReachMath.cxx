// Unit tests of the gradient rule's reach (vtkPeelReachMath.h):
//  - the source map's Jacobian J = M R^-1 M^-1 equals finite differences of
//    the rigid peel's source map built from vtkPeelMath's own functions, for
//    a rotated, scaled, translated template box;
//  - a curling peel's Jacobian is the identity;
//  - one peel: the reach is sqrt(2) times a voxel in template units (plus
//    half a texel for the binary template), the feature reaches are the L1
//    norms of a voxel step at the point and at its source;
//  - two peels: the first peel's reach bounds the offsets through every
//    subset of the second's motion (a brute force over both subsets);
//  - values beyond the shader's range are capped at 1e6;
//  - J^T and R^-1 are what the shader receives.
#include "PeelTestCheck.h"
#include "vtkPeelReachMath.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <iostream>

namespace
{
using peeltest::Check;
using namespace vtkPeelMath;

Rows3 ToRows(const glm::dmat4& m)
{
  Rows3 a{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a[r][c] = m[c][r];
    }
  }
  return a;
}

ReachInput MakeInput(const glm::dmat4& templateToData, double degrees)
{
  ReachInput input;
  input.TemplateToData = ToRows(templateToData);
  input.DataToTemplate = ToRows(glm::inverse(templateToData));
  input.AngleDegrees = degrees;
  input.Resolution = glm::ivec3(33, 17, 65);
  return input;
}

double MaxDifference(const Rows3& a, const Rows3& b)
{
  double d = 0.0;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      d = std::max(d, std::abs(a[r][c] - b[r][c]));
    }
  }
  return d;
}
}

int TestPeelReachMath(int, char*[])
{
  // A template box rotated about (1, 2, 3), scaled and moved.
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(10.0, -4.0, 7.0));
  m = glm::rotate(m, 0.7, glm::normalize(glm::dvec3(1.0, 2.0, 3.0)));
  m = glm::scale(m, glm::dvec3(12.0, 8.0, 5.0));
  const double degrees = 110.0;
  const ReachInput peel = MakeInput(m, degrees);

  // J against finite differences of the source map p -> M R^-1 M^-1 p.
  const auto angle = AngleFromDegrees<double>(degrees);
  const glm::dmat4 inverse = glm::inverse(m);
  auto source = [&](const glm::dvec3& p)
  {
    const glm::dvec3 u(inverse * glm::dvec4(p, 1.0));
    return glm::dvec3(m * glm::dvec4(InverseRotateAboutHinge(u, angle), 1.0));
  };
  const Rows3 jacobian = SourceJacobian(peel);
  const glm::dvec3 p(11.0, -3.0, 8.5);
  double error = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    glm::dvec3 h(0.0);
    h[axis] = 1e-3;
    const glm::dvec3 column = (source(p + h) - source(p - h)) / 2e-3;
    for (int r = 0; r < 3; ++r)
    {
      error = std::max(error, std::abs(column[r] - jacobian[r][axis]));
    }
  }
  std::cout << "Jacobian against finite differences: " << error << "\n";
  Check(error < 1e-9, "J = M R^-1 M^-1 is the source map's derivative");

  ReachInput curl = peel;
  curl.Rigid = false;
  Check(MaxDifference(SourceJacobian(curl), IdentityRows3()) == 0.0, "curl: identity Jacobian");

  // One axis-aligned peel, half extents (12, 8, 5), voxels (0.5, 1, 2): a
  // voxel is at most 2 / 5 template units along an axis.
  const glm::dmat4 box = glm::scale(glm::dmat4(1.0), glm::dvec3(12.0, 8.0, 5.0));
  const glm::dvec3 spacing(0.5, 1.0, 2.0);
  std::vector<Reach> one = ComputeReaches({ MakeInput(box, 0.0) }, spacing, false);
  Check(one.size() == 1, "one reach per peel");
  const double voxel = 2.0 / 5.0;
  Check(std::abs(one[0].Gradient - (std::sqrt(2.0) * voxel + 1e-4)) < 1e-12,
    "smooth regions: sqrt(2) voxels in template units");
  Check(
    std::abs(one[0].FeatureHere - 1.05) < 1e-12 && std::abs(one[0].FeatureSource - 1.05) < 1e-12,
    "angle 0: a voxel step is one voxel at the point and at its source");
  std::vector<Reach> binary = ComputeReaches({ MakeInput(box, 0.0) }, spacing, true);
  Check(std::abs(binary[0].Gradient - (std::sqrt(2.0) * (voxel + 0.5 * 2.0 / 16.0) + 1e-4)) < 1e-12,
    "binary template: plus half the coarsest texel (17 points along y)");

  // At 90 degrees about the hinge a voxel step along z at the point is one
  // along x at its source: with voxels of (0.5, 1, 2), 2 / 0.5 = 4 voxels.
  std::vector<Reach> turned = ComputeReaches({ MakeInput(glm::dmat4(1.0), 90.0) }, spacing, false);
  Check(std::abs(turned[0].FeatureSource - 4.05) < 1e-12, "90 degrees: the source's L1 reach");
  const Rows3 r90 = InverseHingeRotation(90.0);
  Check(MaxDifference(turned[0].InverseRotation, r90) == 0.0, "R^-1 handed on");
  Rows3 transposed{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      transposed[r][c] = r90[c][r];
    }
  }
  Check(MaxDifference(turned[0].GradientTransform, transposed) < 1e-15,
    "J^T handed on (J = R^-1 for an identity frame)");

  // Two peels: peel 0 is met after peel 1, so its offsets are d or J1 d.
  const ReachInput first = MakeInput(box, 0.0);
  for (const ReachInput& second : { peel, MakeInput(glm::dmat4(1.0), 90.0) })
  {
    std::vector<Reach> two = ComputeReaches({ first, second }, spacing, false);
    double brute = 0.0;
    for (const Rows3& product : { IdentityRows3(), SourceJacobian(second) })
    {
      const Rows3 toTemplate = MultiplyRows3(first.DataToTemplate, product);
      for (int axis = 0; axis < 3; ++axis)
      {
        for (int r = 0; r < 3; ++r)
        {
          brute = std::max(brute, std::abs(toTemplate[r][axis] * spacing[axis]));
        }
      }
    }
    Check(std::abs(two[0].Gradient - (std::sqrt(2.0) * brute + 1e-4)) < 1e-12,
      "two peels: the first's reach holds the second's motion");
    std::vector<Reach> alone = ComputeReaches({ second }, spacing, false);
    Check(std::abs(two[1].Gradient - alone[0].Gradient) < 1e-15,
      "two peels: the last peel's reach is its own");
  }
  // The second peel turns x steps onto z, the first box's thin axis: with
  // voxels of (2, 1, 0.5) a step of 2 along z is 2 / 5 template units,
  // where alone the largest step is x's 2 / 12.
  const glm::dvec3 coarseX(2.0, 1.0, 0.5);
  const std::vector<Reach> widened =
    ComputeReaches({ first, MakeInput(glm::dmat4(1.0), 90.0) }, coarseX, false);
  Check(std::abs(widened[0].Gradient - (std::sqrt(2.0) * 0.4 + 1e-4)) < 1e-12 &&
      std::abs(ComputeReaches({ first }, coarseX, false)[0].Gradient -
        (std::sqrt(2.0) * 2.0 / 12.0 + 1e-4)) < 1e-12,
    "two peels: the motion above widens the reach");

  // A box far smaller than a voxel: capped for the shader.
  const glm::dmat4 tiny = glm::scale(glm::dmat4(1.0), glm::dvec3(1e-9));
  Check(ComputeReaches({ MakeInput(tiny, 30.0) }, spacing, false)[0].Gradient == 1e6,
    "a reach beyond the shader's range is capped");
  return peeltest::Result();
}
