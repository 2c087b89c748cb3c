// vtkPeelPhantomSource: geometry of both outputs, exact surfaces (50% density
// crossing on the analytic outer surface), labels of the layers and the
// feature, anisotropic spacing, one-voxel axes and invalid spacing.
#include "PeelTestCheck.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>

namespace
{
using peeltest::Check;
int crossingsChecked = 0;

// Checks one phantom configuration.
void CheckPhantom(int nx, int ny, int nz, double sx, double sy, double sz)
{
  vtkNew<vtkPeelPhantomSource> phantom;
  phantom->SetDimensions(nx, ny, nz);
  phantom->SetSpacing(sx, sy, sz);
  phantom->SetOrigin(-3.0, 2.0, 5.0);
  phantom->Update();
  vtkImageData* density = phantom->GetDensityOutput();
  vtkImageData* labels = phantom->GetLabelOutput();

  int dims[3], labelDims[3];
  density->GetDimensions(dims);
  labels->GetDimensions(labelDims);
  Check(dims[0] == nx && dims[1] == ny && dims[2] == nz, "density dimensions");
  Check(labelDims[0] == nx && labelDims[1] == ny && labelDims[2] == nz, "label dimensions");
  double spacing[3];
  density->GetSpacing(spacing);
  Check(spacing[0] == sx && spacing[1] == sy && spacing[2] == sz, "spacing");
  Check(density->GetScalarType() == VTK_UNSIGNED_CHAR, "density is unsigned char");
  Check(vtkUnsignedCharArray::SafeDownCast(density->GetPointData()->GetArray("Density")) != nullptr,
    "density array named Density");
  Check(vtkUnsignedCharArray::SafeDownCast(labels->GetPointData()->GetArray("Labels")) != nullptr,
    "label array named Labels");

  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  // The outer surface is the 50% crossing of the skin density: walk along
  // each axis from the centre and find it by bisection on the exact function.
  const double half = vtkPeelPhantomSource::GetLabelDensity(vtkPeelPhantomSource::Skin) / 2.0;
  // This holds where the skin (6% of the semi-axis) is thicker than the
  // smooth step, so that the next layer's step does not reach the surface.
  const double width = phantom->GetSmoothWidth();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (0.06 * a[axis] <= width)
    {
      continue;
    }
    double inner = 0.97 * a[axis], outer = 1.03 * a[axis];
    for (int it = 0; it < 60; ++it)
    {
      const double mid = 0.5 * (inner + outer);
      double p[3] = { c[0], c[1], c[2] };
      p[axis] += mid;
      (phantom->EvaluateDensity(p) > half ? inner : outer) = mid;
    }
    Check(std::abs(inner - a[axis]) < 1e-9 * a[axis], "50% density crossing on the outer surface");
    ++crossingsChecked;
  }

  // Labels and sampled density at voxel points agree with the exact functions.
  vtkIdType mismatched = 0;
  int seen[7] = { 0, 0, 0, 0, 0, 0, 0 };
  for (vtkIdType id = 0; id < density->GetNumberOfPoints(); ++id)
  {
    double p[3];
    density->GetPoint(id, p);
    const int label = static_cast<int>(labels->GetPointData()->GetScalars()->GetTuple1(id));
    ++seen[label];
    mismatched += label != phantom->EvaluateLabel(p);
    const double expected = std::round(phantom->EvaluateDensity(p));
    mismatched += density->GetPointData()->GetScalars()->GetTuple1(id) != expected;
  }
  Check(mismatched == 0, "sampled outputs equal the exact functions");
  if (nx > 16 && ny > 16 && nz > 16)
  {
    for (int label = 0; label < 7; ++label)
    {
      Check(seen[label] > 0, "every label is present");
    }
  }
  // Deep inside each layer the density is its plateau value.
  double centre[3] = { c[0], c[1], c[2] };
  Check(phantom->EvaluateLabel(centre) == vtkPeelPhantomSource::Interior, "centre is interior");
  double mid[3] = { c[0] + 0.89 * a[0], c[1], c[2] };
  Check(phantom->EvaluateLabel(mid) == vtkPeelPhantomSource::Fat, "fat layer");
  double feature[3];
  double radius;
  vtkPeelPhantomSource::GetFeatureSphere(feature, &radius);
  double inFeature[3] = { c[0] + feature[0] * a[0], c[1] + feature[1] * a[1],
    c[2] + feature[2] * a[2] };
  Check(phantom->EvaluateLabel(inFeature) == vtkPeelPhantomSource::Feature, "feature centre");
  if (radius * std::min(a[0], std::min(a[1], a[2])) > width)
  {
    Check(phantom->EvaluateDensity(inFeature) ==
        vtkPeelPhantomSource::GetLabelDensity(vtkPeelPhantomSource::Feature),
      "feature plateau density");
  }
}
}

int TestPeelPhantomSource(int, char*[])
{
  CheckPhantom(48, 40, 36, 1.0, 1.0, 1.0);
  CheckPhantom(64, 64, 64, 0.5, 0.5, 0.5);
  CheckPhantom(40, 30, 24, 2.0, 2.5, 3.0);
  CheckPhantom(40, 30, 12, 0.1, 1.0, 5.0); // anisotropic spacing
  CheckPhantom(1, 24, 24, 1.0, 1.0, 1.0);  // one-voxel-thick volume
  Check(crossingsChecked >= 3, "the outer surface was checked on at least three axes");

  vtkNew<vtkPeelPhantomSource> phantom;
  const int* d = phantom->GetDimensions();
  Check(d[0] == 128 && d[1] == 128 && d[2] == 128, "default 128^3");
  phantom->SetDimensions(0, 5000, 7);
  d = phantom->GetDimensions();
  Check(d[0] == 1 && d[1] == 4096 && d[2] == 7, "dimensions clamped to [1, 4096]");

  vtkNew<vtkTest::ErrorObserver> errors;
  phantom->AddObserver(vtkCommand::ErrorEvent, errors);
  phantom->SetSpacing(1.0, 0.0, 1.0);
  Check(errors->CheckErrorMessage("Spacing must be positive") == 0, "zero spacing is an error");
  phantom->SetSpacing(1.0, std::nan(""), 1.0);
  Check(errors->CheckErrorMessage("Spacing must be positive") == 0, "NaN spacing is an error");
  const double* s = phantom->GetSpacing();
  Check(s[0] == 1.0 && s[1] == 1.0 && s[2] == 1.0, "invalid spacing keeps the old one");
  return peeltest::Result();
}
