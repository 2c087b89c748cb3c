// vtkPeelTemplateSource against a direct evaluation of docs/DESIGN.md §3.2 at
// every grid point, for several angles and resolutions (including non-cubic
// ones), plus geometry, clamping, thesis regions and streaming.
#include "PeelTestCheck.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPeelMath.h"
#include "vtkPeelTemplateSource.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"

#include <cmath>
#include <iostream>

namespace
{
using peeltest::Check;
void Fail(const char* what)
{
  peeltest::Check(false, what);
}

// Region of a point, written out from the specification's words.
int ExpectedRegion(const double u[3], const double s[3])
{
  auto inFlap = [](const double p[3])
  {
    return std::abs(p[0]) <= 1 && std::abs(p[1]) <= 1 && std::abs(p[2]) <= 1 && p[0] > 0 &&
      p[2] > 0;
  };
  if (inFlap(s))
  {
    return inFlap(u) ? 1 : 3;
  }
  return inFlap(u) ? 2 : 0;
}

// Checks every point of one template against the direct evaluation.
void CheckTemplate(int rx, int ry, int rz, double angle, bool thesis)
{
  vtkNew<vtkPeelTemplateSource> source;
  source->SetResolution(rx, ry, rz);
  source->SetAngle(angle);
  source->SetThesisRegions(thesis);
  source->Update();
  vtkImageData* image = source->GetOutput();

  int dims[3];
  image->GetDimensions(dims);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  if (dims[0] != rx || dims[1] != ry || dims[2] != rz)
  {
    Fail("dimensions equal the resolution");
    return;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (origin[axis] != -1.0 || std::abs(spacing[axis] - 2.0 / (dims[axis] - 1)) > 1e-15)
    {
      Fail("origin -1, spacing 2/(res-1)");
    }
  }
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("PeelTemplate"));
  if (!values || values->GetNumberOfComponents() != 4 ||
    values->GetNumberOfTuples() != static_cast<vtkIdType>(rx) * ry * rz ||
    image->GetPointData()->GetScalars() != values)
  {
    Fail("a 4-component float scalar array named PeelTemplate");
    return;
  }

  // An independent rotation: R_phi^-1 is a rotation by +phi about y.
  vtkNew<vtkTransform> inverse;
  inverse->RotateY(angle);
  const auto exact = vtkPeelMath::AngleFromDegrees<double>(angle);

  int counts[4] = { 0, 0, 0, 0 };
  double maxError = 0.0;
  double maxCoordinateError = 0.0;
  for (int k = 0; k < rz; ++k)
  {
    for (int j = 0; j < ry; ++j)
    {
      for (int i = 0; i < rx; ++i)
      {
        const vtkIdType id = i + static_cast<vtkIdType>(rx) * (j + static_cast<vtkIdType>(ry) * k);
        const double u[3] = { -1.0 + 2.0 * i / (rx - 1), -1.0 + 2.0 * j / (ry - 1),
          -1.0 + 2.0 * k / (rz - 1) };
        double point[3];
        image->GetPoint(id, point);
        for (int axis = 0; axis < 3; ++axis)
        {
          maxCoordinateError = std::max(maxCoordinateError, std::abs(point[axis] - u[axis]));
        }
        double s[3];
        inverse->TransformPoint(u, s);
        // Regions are decided with quadrant-exact sine and cosine so that
        // grid points on the cut plane stay on it at 90 and 180 degrees.
        const double sExact[3] = { u[0] * exact.Cos + u[2] * exact.Sin, u[1],
          -u[0] * exact.Sin + u[2] * exact.Cos };
        int expected = ExpectedRegion(u, sExact);
        if (thesis && expected == 3)
        {
          expected = 1;
        }
        float tuple[4];
        values->GetTypedTuple(id, tuple);
        for (int axis = 0; axis < 3; ++axis)
        {
          maxError = std::max(maxError, std::abs(tuple[axis] - (s[axis] - u[axis])));
        }
        if (tuple[3] != static_cast<float>(expected))
        {
          std::cerr << "region at (" << u[0] << ", " << u[1] << ", " << u[2] << ") is " << tuple[3]
                    << ", expected " << expected << " (angle " << angle << ")\n";
          Fail("region equals the direct evaluation");
          return;
        }
        ++counts[expected];
      }
    }
  }
  // Point coordinates are template coordinates; D is within 1e-5 of s - u'.
  if (maxCoordinateError > 1e-12)
  {
    Fail("point coordinates are template coordinates");
  }
  if (maxError > 1e-5)
  {
    std::cerr << "max displacement error " << maxError << " at angle " << angle << "\n";
    Fail("displacement equals the direct evaluation");
  }
  if (angle == 0.0 && (counts[2] != 0 || counts[3] != 0))
  {
    Fail("angle 0 has neither vacated nor flap-over points");
  }
  if (angle >= 30.0 && rx > 4 && rz > 4 && (counts[2] == 0 || counts[0] == 0))
  {
    Fail("an open peel has vacated and untouched points");
  }
  if (angle >= 30.0 && rx > 4 && rz > 4 && !thesis && counts[3] == 0)
  {
    Fail("an open peel lays flap over untouched material (region 3)");
  }
  if (thesis && counts[3] != 0)
  {
    Fail("thesis regions contain no 3");
  }
}

void CheckZeroAngle()
{
  vtkNew<vtkPeelTemplateSource> source;
  source->SetResolution(9, 8, 7);
  source->SetAngle(0.0);
  source->Update();
  vtkDataArray* values = source->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (values->GetComponent(id, c) != 0.0)
      {
        Fail("angle 0 gives D = 0 everywhere");
        return;
      }
    }
  }
}

void CheckClamping()
{
  vtkNew<vtkPeelTemplateSource> source;
  const int* r = source->GetResolution();
  if (r[0] != 64 || r[1] != 64 || r[2] != 64 || source->GetAngle() != 90.0 ||
    source->GetThesisRegions())
  {
    Fail("defaults: 64^3, 90 degrees, thesis regions off");
  }
  source->SetResolution(1, 600, -5);
  r = source->GetResolution();
  if (r[0] != 2 || r[1] != 512 || r[2] != 2)
  {
    Fail("resolution clamped to [2, 512]");
  }
  source->SetAngle(-10.0);
  if (source->GetAngle() != 0.0)
  {
    Fail("angle clamped below at 0");
  }
  source->SetAngle(200.0);
  if (source->GetAngle() != 180.0)
  {
    Fail("angle clamped above at 180");
  }
  // A NaN angle is rejected with an error and the old angle is kept.
  vtkNew<vtkTest::ErrorObserver> errors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->SetAngle(std::nan(""));
  if (source->GetAngle() != 180.0 || errors->CheckErrorMessage("angle") != 0)
  {
    Fail("a NaN angle is rejected with an error");
  }
  // Setting the same value does not modify the source.
  source->SetResolution(2, 512, 2);
  const vtkMTimeType before = source->GetMTime();
  source->SetResolution(2, 512, 2);
  if (source->GetMTime() != before)
  {
    Fail("setting the same resolution does not modify");
  }
}

void CheckStreaming()
{
  // A piece of the template equals the same piece of the whole.
  vtkNew<vtkPeelTemplateSource> whole;
  whole->SetResolution(12, 10, 14);
  whole->SetAngle(60.0);
  whole->Update();
  vtkNew<vtkPeelTemplateSource> piece;
  piece->SetResolution(12, 10, 14);
  piece->SetAngle(60.0);
  const int extent[6] = { 3, 9, 2, 5, 7, 13 };
  piece->UpdateExtent(extent);
  vtkImageData* part = piece->GetOutput();
  int got[6];
  part->GetExtent(got);
  for (int c = 0; c < 6; ++c)
  {
    if (got[c] != extent[c])
    {
      Fail("streamed piece has the requested extent");
      return;
    }
  }
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        for (int c = 0; c < 4; ++c)
        {
          if (part->GetScalarComponentAsDouble(i, j, k, c) !=
            whole->GetOutput()->GetScalarComponentAsDouble(i, j, k, c))
          {
            Fail("streamed piece equals the whole");
            return;
          }
        }
      }
    }
  }
}
}

int TestPeelTemplateSource(int, char*[])
{
  for (double angle : { 0.0, 30.0, 90.0, 150.0, 180.0 })
  {
    CheckTemplate(17, 33, 9, angle, false);
    CheckTemplate(64, 64, 64, angle, false);
    CheckTemplate(2, 2, 2, angle, false);
    CheckTemplate(5, 5, 5, angle, false);
    CheckTemplate(17, 33, 9, angle, true);
  }
  CheckZeroAngle();
  CheckClamping();
  CheckStreaming();
  return peeltest::Result();
}
