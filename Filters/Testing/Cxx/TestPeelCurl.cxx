// The curling peel template (vtkPeelMath::CurlFlap / CurlSource,
// vtkPeelTemplateSource's Curl type):
//  - at angle 0 (and 1e-9 degrees) the curl is the identity;
//  - CurlSource inverts CurlFlap on the flap F wherever the flap lands in
//    the box: the round trip's largest error over a grid of F, for several
//    angles and curl fractions, must stay below 1e-9 (it is printed, with
//    the share of F the box holds after the curl); so the curl is
//    injective there;
//  - the tip turns by the whole angle, as the rigid flap's does, and a
//    curl fraction of 0.05 is close to the rigid peel;
//  - the template holds exactly D = CurlSource(u) - u and the regions at
//    its grid points; interpolated (as the renderer reads it), its source
//    positions against the exact inverse: the template's inversion error
//    (median and 99th percentile printed; the 99th percentile must stay
//    below half a texel), and the share of points whose smooth region
//    differs from the exact one;
//  - the curl carries no flap point farther from the hinge than it lies
//    (random points, angles and fractions), so CurlCarryBounds holds every
//    curled point of a region, and vtkPeel::GetPeeledBounds of a curling
//    peel with a box far larger than the volume grows the volume's bounds by
//    what the curl reaches, not by the box.
#include "PeelTestCheck.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkPeelMath.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPeelTemplateSource.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{
using peeltest::Check;
using namespace vtkPeelMath;
}

int TestPeelCurl(int, char*[])
{
  // Identity at angle 0 and nearly 0.
  for (double degrees : { 0.0, 1e-9 })
  {
    const CurlParameters curl = MakeCurl(degrees, 1.0);
    double worst = 0.0;
    for (double x = 0.05; x <= 1.0; x += 0.1)
    {
      for (double z = 0.05; z <= 1.0; z += 0.1)
      {
        const glm::dvec3 s(x, 0.3, z);
        worst = std::max(worst, glm::length(CurlFlap(s, curl) - s));
        worst = std::max(worst, glm::length(CurlSource(s, curl) - s));
      }
    }
    Check(worst < 1e-9, "the curl at " + std::to_string(degrees) + " degrees is the identity");
  }

  // The round trip on F.
  for (double fraction : { 0.25, 0.5, 1.0 })
  {
    for (double degrees : { 30.0, 90.0, 110.0, 150.0, 180.0 })
    {
      const CurlParameters curl = MakeCurl(degrees, fraction);
      double worst = 0.0;
      int inside = 0, total = 0;
      for (int i = 1; i <= 40; ++i)
      {
        for (int k = 1; k <= 40; ++k)
        {
          for (double y : { -0.9, 0.0, 0.7 })
          {
            const glm::dvec3 s(i / 40.0, y, k / 40.0);
            const glm::dvec3 t = CurlFlap(s, curl);
            ++total;
            if (InBox(t))
            {
              ++inside;
              worst = std::max(worst, glm::length(CurlSource(t, curl) - s));
            }
          }
        }
      }
      std::cout << "curl fraction " << fraction << ", " << degrees << " degrees: round trip "
                << worst << ", the box holds " << 100.0 * inside / total << "% of the flap\n";
      Check(worst < 1e-9, "CurlSource inverts CurlFlap");
      Check(inside > 0.5 * total, "most of the flap stays in the box");
    }
  }

  // The tip turns by the whole angle: the cut's direction at the tip.
  for (double degrees : { 60.0, 120.0, 180.0 })
  {
    const CurlParameters curl = MakeCurl(degrees, 0.5);
    const glm::dvec3 d =
      CurlFlap(glm::dvec3(1.0, 0.0, 0.0), curl) - CurlFlap(glm::dvec3(1.0 - 1e-6, 0.0, 0.0), curl);
    const auto a = AngleFromDegrees<double>(degrees);
    const glm::dvec3 rigid = RotateAboutHinge(glm::dvec3(1.0, 0.0, 0.0), a);
    Check(glm::length(glm::normalize(d) - rigid) < 1e-5, "the tip turns by the angle");
  }
  // A small curl fraction is nearly rigid.
  {
    const CurlParameters curl = MakeCurl(110.0, 0.05);
    const auto a = AngleFromDegrees<double>(110.0);
    double worst = 0.0;
    for (double x = 0.05; x <= 1.0; x += 0.1)
    {
      for (double z = 0.05; z <= 0.7; z += 0.1)
      {
        const glm::dvec3 s(x, 0.0, z);
        worst = std::max(worst, glm::length(CurlFlap(s, curl) - RotateAboutHinge(s, a)));
      }
    }
    std::cout << "curl fraction 0.05 against the rigid flap: " << worst << "\n";
    Check(worst < 0.1, "a curl fraction of 0.05 is close to the rigid peel");
  }

  // The template.
  vtkNew<vtkPeel> peel;
  peel->SetTemplateTypeToCurl();
  Check(!peel->IsRigid() && peel->GetCurlFraction() == 0.5, "a curling peel");
  // A NaN fraction (found by PeelFuzz: it made the template NaN) is
  // refused; others are clamped.
  vtkNew<vtkTest::ErrorObserver> errors;
  peel->GetTemplateSource()->AddObserver(vtkCommand::ErrorEvent, errors);
  peel->SetCurlFraction(std::nan(""));
  Check(errors->CheckErrorMessage("curl fraction") == 0 && peel->GetCurlFraction() == 0.5,
    "a NaN curl fraction is refused");
  peel->SetCurlFraction(-3.0);
  Check(peel->GetCurlFraction() == 0.05, "a curl fraction below 0.05 is clamped");
  peel->SetCurlFraction(0.5);
  for (double degrees : { 90.0, 150.0 })
  {
    peel->SetAngle(degrees);
    vtkImageData* t = peel->GetTemplate();
    int dims[3];
    t->GetDimensions(dims);
    auto* values = vtkFloatArray::SafeDownCast(t->GetPointData()->GetScalars());
    const CurlParameters curl = MakeCurl(degrees, 0.5);
    double exactness = 0.0;
    int regionErrors = 0;
    int regions[4] = { 0, 0, 0, 0 };
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const glm::dvec3 u(-1.0 + 2.0 * i / (dims[0] - 1), -1.0 + 2.0 * j / (dims[1] - 1),
            -1.0 + 2.0 * k / (dims[2] - 1));
          const auto sample = EvaluateCurlPeel(u, curl, false);
          const float* v = values->GetPointer(4 * (i + dims[0] * (j + dims[1] * k)));
          exactness = std::max(exactness,
            glm::length(glm::dvec3(v[0], v[1], v[2]) - sample.Displacement) /
              std::max(1.0, glm::length(sample.Displacement)));
          regionErrors += static_cast<int>(v[3]) != sample.Area;
          ++regions[sample.Area];
        }
      }
    }
    Check(exactness < 1e-6 && regionErrors == 0, "the template holds the curl at its points");
    Check(regions[1] > 0 && regions[2] > 0 && regions[3] > 0, "all four regions occur");

    // Interpolated, against the exact inverse, where the source is in F or
    // the point is (where the template decides anything).
    vtkPeelMath::TemplateGrid grid;
    grid.Values = values->GetPointer(0);
    grid.Size = glm::ivec3(dims[0], dims[1], dims[2]);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    std::vector<double> errors;
    int differing = 0, counted = 0;
    for (int n = 0; n < 200000; ++n)
    {
      const glm::dvec3 u(coordinate(random), coordinate(random), coordinate(random));
      const glm::dvec3 exact = CurlSource(u, curl);
      if (!InFlap(exact) && !InFlap(u))
      {
        continue;
      }
      glm::dvec3 d;
      int region;
      FetchTemplate(grid, u, d, region);
      errors.push_back(glm::length(u + d - exact));
      differing += Classify(u, u + d) != Classify(u, exact);
      ++counted;
    }
    std::sort(errors.begin(), errors.end());
    const double median = errors[errors.size() / 2];
    const double p99 = errors[errors.size() * 99 / 100];
    const double texel = 2.0 / (dims[0] - 1);
    std::cout << degrees << " degrees, 64^3 curl template: interpolated source vs the exact "
              << "inverse: median " << median << ", 99th percentile " << p99 << ", largest "
              << errors.back() << " (texel " << texel << "); smooth regions differ at "
              << 100.0 * differing / counted << "% of " << counted << " points\n";
    Check(p99 < 0.5 * texel, "the template's inversion error is below half a texel");
    Check(differing < 0.01 * counted, "smooth regions from the template are right at 99%");
  }
  {
    // The curl never carries a point away from the hinge.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = -1.0;
    for (int trial = 0; trial < 20000; ++trial)
    {
      const vtkPeelMath::CurlParameters curl =
        vtkPeelMath::MakeCurl(180.0 * unit(random), unit(random));
      const glm::dvec3 s(unit(random), 2.0 * unit(random) - 1.0, unit(random));
      const glm::dvec3 c = vtkPeelMath::CurlFlap(s, curl);
      worst = std::max(worst, std::hypot(c.x, c.z) - std::hypot(s.x, s.z));
    }
    std::cout << "curl: largest growth of the distance from the hinge " << worst << "\n";
    Check(worst < 1e-12, "the curl carries no point away from the hinge");
    // A region's curled flap points lie in its carry bounds.
    const glm::dvec3 lo(-0.3, -0.5, 0.1), hi(0.4, 0.2, 0.6);
    glm::dvec3 carriedLo, carriedHi;
    Check(vtkPeelMath::CurlCarryBounds(lo, hi, carriedLo, carriedHi), "a region with flap points");
    int outside = 0;
    for (int trial = 0; trial < 5000; ++trial)
    {
      const glm::dvec3 s(0.4 * unit(random), -0.5 + 0.7 * unit(random), 0.1 + 0.5 * unit(random));
      const glm::dvec3 c = vtkPeelMath::CurlFlap(s, vtkPeelMath::MakeCurl(150.0, 0.7));
      outside += glm::any(glm::lessThan(c, carriedLo - 1e-12)) ||
        glm::any(glm::greaterThan(c, carriedHi + 1e-12));
    }
    Check(outside == 0, "every curled flap point of the region lies in its carry bounds");
    Check(!vtkPeelMath::CurlCarryBounds(
            glm::dvec3(-0.9, -1, -0.9), glm::dvec3(-0.1, 1, 0.5), carriedLo, carriedHi),
      "a region without flap points carries nothing");

    // A box 40 times the volume's size: the curl adds what it reaches.
    vtkNew<vtkPeel> big;
    big->SetTemplateTypeToCurl();
    big->SetAngle(120.0);
    big->SetSurfacePoint(10.0, 10.0, 20.0);
    big->SetNormal(0.0, 0.0, 1.0);
    big->SetHalfExtents(800.0, 800.0, 800.0);
    big->SetDepth(5.0);
    const double view[3] = { 0.0, -0.6, 0.8 };
    big->UpdateTemplateMatrix(view);
    const double volume[6] = { 0.0, 20.0, 0.0, 20.0, 0.0, 20.0 };
    double peeled[6], box[6];
    big->GetPeeledBounds(volume, peeled);
    big->GetTemplateBounds(box);
    double grown = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      grown = std::max({ grown, volume[2 * axis] - peeled[2 * axis],
        peeled[2 * axis + 1] - volume[2 * axis + 1] });
    }
    std::cout << "curl, box 40x the volume: the bounds grow by " << grown << " (box half extent "
              << 0.5 * (box[1] - box[0]) << ")\n";
    Check(grown > 0.0 && grown < 60.0,
      "a large curling box grows the bounds by what the curl reaches, not by the box");
  }
  return peeltest::Result();
}
