// vtkPeelDeformFilter applies the sampling rules of docs/DESIGN.md §3.3 on the
// CPU. On a linear volume f = x + 2y + 3z (trilinear interpolation is exact)
// with a fixed axis-aligned peel at 90 degrees, chosen output points have
// exactly known values in each region; the output grows to hold the box; the
// input is never modified; bad input gives clear errors.
#include "PeelTestCheck.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>

namespace
{
using peeltest::Check;

double F(double x, double y, double z)
{
  return x + 2.0 * y + 3.0 * z;
}

vtkNew<vtkImageData> LinearVolume(int n)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    values->SetValue(id, static_cast<float>(F(p[0], p[1], p[2])));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

double At(vtkImageData* image, int i, int j, int k)
{
  return image->GetScalarComponentAsDouble(i, j, k, 0);
}

void PlaceFixed(vtkPeel* peel, double cx, double cy, double cz, double s)
{
  vtkNew<vtkMatrix4x4> m;
  for (int i = 0; i < 3; ++i)
  {
    m->SetElement(i, i, s);
  }
  m->SetElement(0, 3, cx);
  m->SetElement(1, 3, cy);
  m->SetElement(2, 3, cz);
  peel->SetTemplateMatrix(m);
  peel->SetOrientationModeToFixed();
  const double any[3] = { 0.0, 0.0, 1.0 };
  peel->UpdateTemplateMatrix(any);
}
}

int TestPeelDeformFilter(int, char*[])
{
  auto input = LinearVolume(21);
  const uint64_t before = peeltest::HashScalars(input);

  vtkNew<vtkPeel> peel;
  peel->SetAngle(90.0);
  PlaceFixed(peel, 10.0, 10.0, 10.0, 4.0);
  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputData(input);
  deform->SetPeel(peel);
  deform->Update();
  vtkImageData* out = deform->GetOutput();

  // Template point u' = (p - c) / 4; at 90 degrees its source is (z, y, -x).
  // u' = (0.5, 0, 0.5): vacated -> empty (the input's minimum, 0).
  Check(At(out, 12, 10, 12) == 0.0, "region 2 (the cut) is empty");
  // u' = (-0.5, 0.25, 0.5): flap over untouched -> f at c + 4 (0.5, 0.25, 0.5).
  Check(std::abs(At(out, 8, 11, 12) - F(12, 11, 12)) < 1e-4, "region 3 reads the flap");
  // u' = (0.5, 0, -0.5): below the cut -> untouched.
  Check(std::abs(At(out, 12, 10, 8) - F(12, 10, 8)) < 1e-4, "region 0 is untouched");
  // Outside the box: untouched.
  Check(std::abs(At(out, 2, 3, 4) - F(2, 3, 4)) < 1e-4, "outside the box is untouched");

  // Region 3 with an opacity function: where the flap would be invisible,
  // what lies below shows.
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(F(12, 11, 12) + 1.0, 0.0);
  opacity->AddPoint(F(12, 11, 12) + 2.0, 1.0);
  deform->SetScalarOpacity(opacity);
  deform->Update();
  Check(std::abs(At(deform->GetOutput(), 8, 11, 12) - F(8, 11, 12)) < 1e-4,
    "region 3: an invisible flap leaves the material below");
  deform->SetScalarOpacity(nullptr);

  // A binary mask (0 where x >= 12), read where each value comes from: the
  // flap over untouched material at (8, 11, 12) comes from (12, 11, 12),
  // masked, so what lies below shows; masked material keeps its value and is
  // 0 in the material mask; a mask on another grid is an error.
  {
    vtkNew<vtkImageData> binary;
    binary->CopyStructure(input);
    binary->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    for (vtkIdType id = 0; id < binary->GetNumberOfPoints(); ++id)
    {
      double q[3];
      binary->GetPoint(id, q);
      binary->GetPointData()->GetScalars()->SetTuple1(id, q[0] >= 11.5 ? 0.0 : 1.0);
    }
    const uint64_t maskBefore = peeltest::HashScalars(binary);
    deform->SetBinaryMaskData(binary);
    deform->GenerateMaterialMaskOn();
    deform->Update();
    vtkImageData* masked = deform->GetOutput();
    auto* material =
      vtkUnsignedCharArray::SafeDownCast(masked->GetPointData()->GetArray("vtkPeelMaterialMask"));
    auto materialAt = [&](int i, int j, int k)
    {
      int ijk[3] = { i, j, k };
      return material ? material->GetValue(masked->ComputePointId(ijk)) : 255;
    };
    Check(std::abs(At(masked, 8, 11, 12) - F(8, 11, 12)) < 1e-4 && materialAt(8, 11, 12) == 1,
      "binary mask: a flap whose source is masked shows what lies below");
    Check(std::abs(At(masked, 16, 10, 10) - F(16, 10, 10)) < 1e-4 && materialAt(16, 10, 10) == 0,
      "binary mask: masked material keeps its value and is left out of the material mask");
    Check(std::abs(At(masked, 2, 3, 4) - F(2, 3, 4)) < 1e-4 && materialAt(2, 3, 4) == 1,
      "binary mask: unmasked material is material");
    Check(deform->GetBinaryMask() == binary.Get() && peeltest::HashScalars(binary) == maskBefore,
      "binary mask: held, not modified");
    vtkNew<vtkImageData> other;
    other->SetDimensions(5, 5, 5);
    other->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkNew<vtkTest::ErrorObserver> maskErrors;
    deform->AddObserver(vtkCommand::ErrorEvent, maskErrors);
    deform->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, maskErrors);
    deform->SetBinaryMaskData(other);
    deform->Update();
    Check(maskErrors->CheckErrorMessage("is not on the input's grid") == 0,
      "binary mask: a mask on another grid is an error");
    deform->SetBinaryMaskData(nullptr);
    deform->GenerateMaterialMaskOff();
    deform->Update();
  }

  // A small angle keeps flap material where it was (region 1), displaced.
  peel->SetAngle(20.0);
  deform->Update();
  {
    // u' = (0.5, 0, 0.5): source R^-1 u' = (0.5 c + 0.5 s, 0, -0.5 s + 0.5 c).
    const double c = std::cos(20.0 * 3.14159265358979323846 / 180.0);
    const double s = std::sin(20.0 * 3.14159265358979323846 / 180.0);
    const double sx = 10.0 + 4.0 * (0.5 * c + 0.5 * s), sz = 10.0 + 4.0 * (-0.5 * s + 0.5 * c);
    Check(std::abs(At(deform->GetOutput(), 12, 10, 12) - F(sx, 10, sz)) < 1e-3,
      "region 1 reads the rotated source");
  }
  peel->SetAngle(90.0);

  // The empty value is configurable.
  deform->SetEmptyValue(-7.0);
  deform->Update();
  Check(At(deform->GetOutput(), 12, 10, 12) == -7.0, "the empty value is used");
  deform->SetEmptyValue(std::nan(""));

  // A box that sticks out of the volume grows the output's extent, and the
  // flap rotated outside the volume is kept. The box (x, z in [14, 22] x
  // [13, 21]) is held as far as the flap carries the volume into it: the
  // volume turned about the hinge (x = 18, z = 17) spans x in [15, 35] and
  // z in [-1, 19], so the box's part beyond x = 20 is kept and its plane
  // z = 21, which nothing reaches, is left out.
  PlaceFixed(peel, 18.0, 10.0, 17.0, 4.0);
  deform->Update();
  int extent[6];
  deform->GetOutput()->GetExtent(extent);
  Check(extent[0] == 0 && extent[1] == 22 && extent[5] == 20,
    "the extent holds the box as far as the flap reaches");
  // u' = (-0.5, 0, 0.25) -> p (16, 10, 18), source (0.25, 0, 0.5) -> (19, 10, 19):
  // flap material from inside the volume.
  Check(std::abs(At(deform->GetOutput(), 16, 10, 18) - F(19, 10, 19)) < 1e-4,
    "flap material is read from inside the volume");
  // u' = (0.75, 0, -0.75) -> p (21, 10, 14), below the cut and outside the
  // input: empty.
  Check(At(deform->GetOutput(), 21, 10, 14) == 0.0, "outside the volume is empty");

  // The material mask: off by default; on, 1 exactly where the output holds
  // material and 0 where it is empty, whatever the empty value (here one
  // the material also takes: f(0, 0, 0) = 0), the scalars still active.
  Check(!deform->GetGenerateMaterialMask() &&
      !deform->GetOutput()->GetPointData()->GetArray("vtkPeelMaterialMask"),
    "no material mask by default");
  deform->SetEmptyValue(0.0);
  deform->GenerateMaterialMaskOn();
  deform->Update();
  auto* mask = vtkUnsignedCharArray::SafeDownCast(
    deform->GetOutput()->GetPointData()->GetArray("vtkPeelMaterialMask"));
  Check(mask && mask->GetNumberOfTuples() == deform->GetOutput()->GetNumberOfPoints(),
    "the material mask has a value per output point");
  Check(deform->GetOutput()->GetPointData()->GetScalars()->GetName() == std::string("f"),
    "the scalars stay the active array");
  if (mask)
  {
    auto maskAt = [&](int i, int j, int k)
    {
      return mask->GetValue(
        deform->GetOutput()->ComputePointId(std::array<int, 3>{ i, j, k }.data()));
    };
    Check(maskAt(16, 10, 18) == 1, "the mask: flap material is material");
    Check(maskAt(21, 10, 14) == 0, "the mask: outside the volume is empty");
    Check(maskAt(0, 0, 0) == 1 && At(deform->GetOutput(), 0, 0, 0) == 0.0,
      "the mask: material with the empty value is material");
    Check(maskAt(2, 3, 4) == 1, "the mask: untouched material is material");
    // Where the flap left its place (u' = (0.5, 0, 0.25) at 90 degrees: its
    // source (0.25, 0, -0.5) is below the cut, vacated).
    Check(maskAt(20, 10, 18) == 0, "the mask: the vacated region is empty");
  }
  deform->SetMaterialMaskArrayName("material");
  deform->Update();
  Check(deform->GetOutput()->GetPointData()->GetArray("material") != nullptr,
    "the mask array's name is configurable");
  deform->GenerateMaterialMaskOff();
  deform->SetEmptyValue(std::nan(""));

  // Smooth regions: on a coarse 5^3 template, u' = (0.2, 0, 0.6) is in the
  // flap and its source (0.6, 0, -0.2) is not (vacated, empty), but its
  // nearest grid point (0, 0, 0.5) is untouched. The binary mask keeps the
  // material; smooth regions (the default) cut it, as the exact peel does.
  Check(deform->GetSmoothRegions(), "smooth regions are the default");
  peel->SetTemplateResolution(5, 5, 5);
  PlaceFixed(peel, 10.0, 10.0, 10.0, 5.0);
  deform->SmoothRegionsOff();
  deform->Update();
  Check(std::abs(At(deform->GetOutput(), 11, 10, 13) - F(11, 10, 13)) < 1e-4,
    "binary regions: the nearest grid point decides");
  deform->SmoothRegionsOn();
  deform->Update();
  Check(At(deform->GetOutput(), 11, 10, 13) == 0.0, "smooth regions: the exact region decides");

  Check(peeltest::HashScalars(input) == before, "the input is not modified");

  // Bad input.
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkPeelDeformFilter> bad;
  bad->AddObserver(vtkCommand::ErrorEvent, errors);
  bad->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkImageData> vectors;
  vectors->SetDimensions(4, 4, 4);
  vectors->AllocateScalars(VTK_FLOAT, 3);
  bad->SetInputData(vectors);
  bad->SetPeel(peel);
  bad->IndependentComponentsOff();
  bad->Update();
  Check(errors->CheckErrorMessage("3 components; the peel reads 1 to 4 independent components, "
                                  "or 2 or 4 dependent ones") == 0,
    "three dependent components are an error");
  bad->IndependentComponentsOn();
  vtkNew<vtkImageData> fiveComponents;
  fiveComponents->SetDimensions(4, 4, 4);
  fiveComponents->AllocateScalars(VTK_FLOAT, 5);
  bad->SetInputData(fiveComponents);
  bad->Update();
  Check(errors->CheckErrorMessage("5 components") == 0, "five components are an error");
  bad->SetScalarOpacity(4, opacity);
  Check(errors->CheckErrorMessage("There is no component 4") == 0 && !bad->GetScalarOpacity(4),
    "an opacity function for component 4 is an error");
  vtkNew<vtkImageData> empty;
  bad->SetInputData(empty);
  bad->Update();
  Check(errors->CheckErrorMessage("no point scalars") == 0, "an empty image is an error");
  return peeltest::Result();
}
