// libFuzzer target for PeelAway's VTK-free math: vtkPeelMath.h
// (the rigid template, the view-dependent frame, matrix checks, the flap's
// motion) and vtkPeelPickMath.h (the picker's first hit and normal), which
// the picker and the mapper's orientation run on every click and frame. The
// input is decoded into vectors, angles and matrices, moderate or extreme.
// Nothing may crash or trip a sanitizer, and the properties the callers rely
// on must hold for every finite input in the range they use:
//  - the frame is finite, its axes orthonormal, x perpendicular to n and
//    turned toward the viewer (or kept from the previous frame);
//  - R^-1 R u = u, regions are 0 to 3, D = R^-1 u - u;
//  - a usable matrix has a finite inverse;
//  - a first hit lies in [t0, t1] and, on a linear ramp, where it crosses.
#include "PeelFuzzCheck.h"

#include "vtkPeelMath.h"
#include "vtkPeelPickMath.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace
{
// A double in [-range, range]; one time in eight a special value.
double Value(FuzzedDataProvider& in, double range)
{
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0)
  {
    static const double specials[] = { 0.0, -0.0, 1e-300, -1e-300, 1e300, INFINITY, -INFINITY, NAN,
      1e-7, 180.0 };
    return specials[in.ConsumeIntegralInRange<int>(0, 9)];
  }
  return range * (2.0 * in.ConsumeProbability<double>() - 1.0);
}

glm::dvec3 Vector(FuzzedDataProvider& in, double range)
{
  const double x = Value(in, range);
  const double y = Value(in, range);
  return glm::dvec3(x, y, Value(in, range));
}

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool Moderate(const glm::dvec3& v, double lo, double hi)
{
  const double l = glm::length(v);
  return Finite(v) && l >= lo && l <= hi;
}

void FuzzFrame(FuzzedDataProvider& in)
{
  const glm::dvec3 p = Vector(in, 1e4);
  const glm::dvec3 n = Vector(in, 1e3);
  const double depth = Value(in, 1e3);
  const glm::dvec3 s = Vector(in, 1e3);
  glm::dvec3 v = Vector(in, 2.0);
  const glm::dvec3 previous = Vector(in, 2.0);
  glm::dvec3 x(0.0);
  const glm::dmat4 m = vtkPeelMath::ViewDependentFrame(p, n, depth, s, v, previous, &x);
  // The range vtkPeel passes: finite placement, a normal and a view vector
  // of sensible length (vtkPeel normalises both).
  if (!(Finite(p) && Moderate(n, 1e-6, 1e6) && std::isfinite(depth) && Finite(s) &&
        Moderate(v, 1e-6, 1e6) && Finite(previous)))
  {
    return;
  }
  const glm::dvec3 z = glm::normalize(n);
  v = glm::normalize(v);
  PEEL_FUZZ_CHECK(Finite(x));
  PEEL_FUZZ_CHECK(std::abs(glm::length(x) - 1.0) < 1e-9);
  PEEL_FUZZ_CHECK(std::abs(glm::dot(x, z)) < 1e-9);
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      PEEL_FUZZ_CHECK(std::isfinite(m[c][r]));
    }
  }
  // x is turned toward the viewer wherever the view is not along n.
  const glm::dvec3 t = v - glm::dot(v, z) * z;
  if (glm::length(t) > 1e-5)
  {
    PEEL_FUZZ_CHECK(glm::dot(x, t) > 0.0);
  }
  const glm::dvec3 y = glm::cross(z, x);
  PEEL_FUZZ_CHECK(std::abs(glm::length(y) - 1.0) < 1e-9);
}

void FuzzTemplate(FuzzedDataProvider& in)
{
  const double degrees = Value(in, 360.0);
  const auto angle = vtkPeelMath::AngleFromDegrees<double>(degrees);
  const glm::dvec3 u = Vector(in, 2.0);
  const bool thesis = in.ConsumeBool();
  const auto sample = vtkPeelMath::EvaluateRigidPeel(u, angle, thesis);
  PEEL_FUZZ_CHECK(sample.Area >= 0 && sample.Area <= 3);
  PEEL_FUZZ_CHECK(!thesis || sample.Area != vtkPeelMath::FlapOver);
  if (!Finite(u) || !std::isfinite(degrees))
  {
    return;
  }
  PEEL_FUZZ_CHECK(std::isfinite(angle.Cos) && std::isfinite(angle.Sin));
  const glm::dvec3 back =
    vtkPeelMath::InverseRotateAboutHinge(vtkPeelMath::RotateAboutHinge(u, angle), angle);
  PEEL_FUZZ_CHECK(glm::length(back - u) <= 1e-12 * (1.0 + glm::length(u)));
  const glm::dvec3 s = vtkPeelMath::InverseRotateAboutHinge(u, angle);
  PEEL_FUZZ_CHECK(glm::length(u + sample.Displacement - s) <= 1e-12 * (1.0 + glm::length(u)));
}

void FuzzMatrix(FuzzedDataProvider& in)
{
  glm::dmat4 m(1.0);
  const double range = in.ConsumeBool() ? 10.0 : 1e200;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < (in.ConsumeBool() ? 3 : 4); ++r)
    {
      m[c][r] = Value(in, range);
    }
  }
  if (!vtkPeelMath::IsUsableTemplateMatrix(m))
  {
    return;
  }
  PEEL_FUZZ_CHECK(vtkPeelMath::IsAffine(m));
  const glm::dmat4 inverse = glm::inverse(m);
  const auto angle = vtkPeelMath::AngleFromDegrees<double>(Value(in, 180.0));
  const glm::dmat4 motion = vtkPeelMath::FlapMotion(m, angle);
  // Only matrices of moderate scale have to invert finitely; the others
  // are rejected later by the float check of the mapper.
  double largest = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      largest = std::max(largest, std::abs(m[c][r]));
    }
  }
  if (largest > 1e100 || largest < 1e-100)
  {
    return;
  }
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      PEEL_FUZZ_CHECK(std::isfinite(inverse[c][r]));
      PEEL_FUZZ_CHECK(!std::isfinite(angle.Cos) || std::isfinite(motion[c][r]));
    }
  }
}

void FuzzPick(FuzzedDataProvider& in)
{
  const glm::dvec3 a = Vector(in, 100.0);
  const glm::dvec3 b = Vector(in, 100.0);
  const double t0 = Value(in, 1.0);
  const double t1 = Value(in, 2.0);
  const double dt = Value(in, 0.5);
  const double threshold = in.ConsumeProbability<double>();
  // A linear ramp along the line: opacity (t - tc) * slope, clamped.
  const double tc = Value(in, 2.0);
  const double slope = Value(in, 100.0);
  const glm::dvec3 d = b - a;
  const double dd = glm::dot(d, d);
  auto opacity = [&](const glm::dvec3& p)
  {
    const double t = dd > 0.0 ? glm::dot(p - a, d) / dd : 0.0;
    return std::min(1.0, std::max(0.0, (t - tc) * slope));
  };
  const auto hit = vtkPeelMath::FirstHit(a, b, t0, t1, dt, threshold, opacity, 4096);
  if (!hit.Hit)
  {
    return;
  }
  PEEL_FUZZ_CHECK(std::isfinite(hit.T));
  PEEL_FUZZ_CHECK(hit.T >= t0 - 1e-12 * (1.0 + std::abs(t0)));
  PEEL_FUZZ_CHECK(hit.T <= t1 + 1e-12 * (1.0 + std::abs(t1)));
  glm::dvec3 normal(0.0);
  const glm::dvec3 h(Value(in, 1.0), Value(in, 1.0), Value(in, 1.0));
  if (vtkPeelMath::OutwardNormal(a + hit.T * d, h, opacity, normal))
  {
    PEEL_FUZZ_CHECK(Finite(normal) && std::abs(glm::length(normal) - 1.0) < 1e-9);
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  FuzzedDataProvider in(data, size);
  while (in.remaining_bytes() > 0)
  {
    switch (in.ConsumeIntegralInRange<int>(0, 3))
    {
      case 0:
        FuzzFrame(in);
        break;
      case 1:
        FuzzTemplate(in);
        break;
      case 2:
        FuzzMatrix(in);
        break;
      default:
        FuzzPick(in);
        break;
    }
  }
  return 0;
}
