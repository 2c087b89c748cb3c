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
//    differs from the exact one.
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
  return peeltest::Result();
}
