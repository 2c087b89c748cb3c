// vtkPeelPicker under maximum intensity projection picks where the drawn
// ray's maximum is: on the phantom's upper half seen from above (the bone
// shell is the maximum of every ray that meets it), a pick on the intact
// shell lands in the shell, a pick through the peel's opening lands at the
// maximum of what is left there (darker than the shell: it is gone from the
// opening), and with the peel off the same pixel picks the shell again.
// Each pick is checked against vtkPeelDeformFilter's output with the same
// peel (on a 4x finer grid), sampled along the pick's ray independently of
// the picker: within a voxel of the pick along the ray (where the maximum
// sits at a cut, the CPU output's grid moves the cut by up to that much)
// its largest value is within 2 of the ray's maximum, and the pick lies on
// the ray.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCoordinate.h"
#include "vtkExtractVOI.h"
#include "vtkImageInterpolator.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPicker.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
using peeltest::Check;

struct Ray
{
  double Near[3];
  double Far[3];
};

// The world ray through a display pixel.
Ray PixelRay(vtkRenderer* renderer, double x, double y)
{
  Ray ray;
  for (int end = 0; end < 2; ++end)
  {
    renderer->SetDisplayPoint(x, y, end);
    renderer->DisplayToWorld();
    const double* w = renderer->GetWorldPoint();
    double* out = end ? ray.Far : ray.Near;
    for (int i = 0; i < 3; ++i)
    {
      out[i] = w[i] / w[3];
    }
  }
  return ray;
}

// The largest value of image along the ray (inside its bounds), sampled
// every 0.05 voxel; the image's value at point.
struct Reference
{
  vtkNew<vtkImageInterpolator> Interpolator;
  double Bounds[6];
  explicit Reference(vtkImageData* image)
  {
    this->Interpolator->SetInterpolationModeToLinear();
    this->Interpolator->Initialize(image);
    image->GetBounds(this->Bounds);
  }
  bool Inside(const double p[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      if (p[i] < this->Bounds[2 * i] || p[i] > this->Bounds[2 * i + 1])
      {
        return false;
      }
    }
    return true;
  }
  double Value(const double p[3]) { return this->Interpolator->Interpolate(p[0], p[1], p[2], 0); }
  // The largest value within a voxel of p along the ray: where the maximum
  // sits at a cut, the CPU output's grid moves the cut by up to that much.
  double Near(const double p[3], const Ray& ray)
  {
    double d[3];
    for (int k = 0; k < 3; ++k)
    {
      d[k] = ray.Far[k] - ray.Near[k];
    }
    vtkMath::Normalize(d);
    double best = -1.0;
    for (int i = -20; i <= 20; ++i)
    {
      const double q[3] = { p[0] + 0.05 * i * d[0], p[1] + 0.05 * i * d[1],
        p[2] + 0.05 * i * d[2] };
      if (this->Inside(q))
      {
        best = std::max(best, this->Value(q));
      }
    }
    return best;
  }
  double ArgMax[3] = { 0, 0, 0 };
  double Maximum(const Ray& ray)
  {
    double best = -1.0;
    const double length = std::sqrt(vtkMath::Distance2BetweenPoints(ray.Near, ray.Far));
    const int n = static_cast<int>(length / 0.05);
    for (int i = 0; i <= n; ++i)
    {
      double p[3];
      for (int k = 0; k < 3; ++k)
      {
        p[k] = ray.Near[k] + (ray.Far[k] - ray.Near[k]) * i / n;
      }
      if (this->Inside(p) && this->Value(p) > best)
      {
        best = this->Value(p);
        std::copy(p, p + 3, this->ArgMax);
      }
    }
    return best;
  }
};

double DistanceToRay(const double p[3], const Ray& ray)
{
  double d[3], v[3];
  for (int i = 0; i < 3; ++i)
  {
    d[i] = ray.Far[i] - ray.Near[i];
    v[i] = p[i] - ray.Near[i];
  }
  double c[3];
  vtkMath::Cross(d, v, c);
  return vtkMath::Norm(c) / vtkMath::Norm(d);
}
}

int TestPeelPickerMaximumIntensity(int, char*[])
{
  auto phantom = peeltest::MakePhantom(64);
  vtkNew<vtkExtractVOI> upper;
  upper->SetInputConnection(phantom->GetOutputPort(0));
  upper->SetVOI(0, 63, 0, 63, 32, 63);
  upper->Update();
  peeltest::Scene scene(phantom, 200, 200);
  peeltest::ConfigureMapper(scene.Mapper, upper);
  scene.Mapper->SetBlendModeToMaximumIntensity();
  const double direction[3] = { 0.0, -0.5, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, phantom, direction, 0.6);
  scene.Peel->SetAngle(120.0);
  peeltest::LookAt(scene.Renderer, phantom, 20.0, 60.0);
  scene.Window->Render(); // orients the peel for this view

  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputConnection(upper->GetOutputPort());
  deform->SetPeel(scene.Peel);
  deform->SetScalarOpacity(scene.Volume->GetProperty()->GetScalarOpacity());
  // A finer grid: the CPU output holds the cut on its grid, and its
  // interpolation across the cut makes values the sampling rules never do.
  deform->SetSubdivision(4);
  deform->Update();
  Reference peeled(deform->GetOutput());
  Reference plain(upper->GetOutput());

  // The pixel of the opening's centre (the surface point) and one on the
  // intact shell, a third of the way from the phantom's centre to the left.
  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  const double* s = scene.Peel->GetSurfacePoint();
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  coordinate->SetValue(s[0], s[1], s[2] - 0.3 * a[2]);
  const double* opening = coordinate->GetComputedDoubleDisplayValue(scene.Renderer);
  const double openingPixel[2] = { opening[0], opening[1] };
  coordinate->SetValue(c[0] - 0.6 * a[0], c[1], c[2] + 0.3 * a[2]);
  const double* shell = coordinate->GetComputedDoubleDisplayValue(scene.Renderer);
  const double shellPixel[2] = { shell[0], shell[1] };

  vtkNew<vtkPeelPicker> picker;
  auto check = [&](const double pixel[2], Reference& reference, const std::string& what)
  {
    const Ray ray = PixelRay(scene.Renderer, pixel[0], pixel[1]);
    const bool hit = picker->Pick(pixel[0], pixel[1], 0.0, scene.Renderer) != 0;
    Check(hit, what + ": a pick");
    if (!hit)
    {
      return -1.0;
    }
    const double* p = picker->GetPickPosition();
    const double value = reference.Near(p, ray);
    const double maximum = reference.Maximum(ray);
    const double off = DistanceToRay(p, ray);
    std::cout << what << ": value within a voxel of the pick " << value << ", the ray's maximum "
              << maximum << ", " << off << " from the ray, "
              << std::sqrt(vtkMath::Distance2BetweenPoints(p, reference.ArgMax))
              << " from the reference's maximum\n";
    Check(value >= maximum - 2.0, what + ": the pick is at the ray's maximum");
    Check(off < 1e-6, what + ": the pick is on the ray");
    return value;
  };
  const double onShell = check(shellPixel, peeled, "on the intact shell");
  const double inOpening = check(openingPixel, peeled, "through the opening");
  Check(inOpening < onShell - 20.0, "through the opening the maximum is below the shell's");
  scene.Mapper->PeelEnabledOff();
  scene.Window->Render();
  const double withoutPeel = check(openingPixel, plain, "through the opening, peel off");
  Check(withoutPeel > inOpening + 20.0, "with the peel off, the same pixel picks the shell");
  return peeltest::Result();
}
