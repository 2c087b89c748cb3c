// vtkPeelFeatureField: the signed max-norm distance field of a feature
// (exact values against a brute-force distance on random masks, the clamp,
// the encoding), recomputation when the mask or the label changes, the
// errors of Check() for bad masks, and that the mask is not modified. Also
// vtkPeelMath::FeatureAlignedRegion, the rule the shader and the CPU share.
#include "PeelTestCheck.h"

#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPeelFeatureField.h"
#include "vtkPeelMath.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
using peeltest::Check;

vtkSmartPointer<vtkImageData> MakeMask(int nx, int ny, int nz)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->SetDimensions(nx, ny, nz);
  mask->AllocateScalars(VTK_INT, 1);
  mask->GetPointData()->GetScalars()->Fill(0);
  return mask;
}

int* Labels(vtkImageData* mask)
{
  return vtkIntArray::SafeDownCast(mask->GetPointData()->GetScalars())->GetPointer(0);
}

double FieldAt(vtkPeelFeatureField* field, int i, int j, int k)
{
  vtkImageData* f = field->GetField();
  int dims[3];
  f->GetDimensions(dims);
  auto* v = vtkUnsignedCharArray::SafeDownCast(f->GetPointData()->GetScalars());
  return vtkPeelFeatureField::Decode(v->GetValue(i + dims[0] * (j + dims[1] * k)));
}

/// The expected value: 0.5 - d inside, d - 0.5 outside, d the max-norm
/// distance to the other class clamped to MaximumDistance.
double Expected(vtkImageData* mask, int label, int i, int j, int k)
{
  int dims[3];
  mask->GetDimensions(dims);
  const int* l = Labels(mask);
  const bool inside = l[i + dims[0] * (j + dims[1] * k)] == label;
  int d = vtkPeelFeatureField::MaximumDistance;
  for (int z = 0; z < dims[2]; ++z)
  {
    for (int y = 0; y < dims[1]; ++y)
    {
      for (int x = 0; x < dims[0]; ++x)
      {
        if ((l[x + dims[0] * (y + dims[1] * z)] == label) != inside)
        {
          d = std::min(d, std::max({ std::abs(x - i), std::abs(y - j), std::abs(z - k) }));
        }
      }
    }
  }
  return inside ? 0.5 - d : d - 0.5;
}
}

int TestPeelFeatureField(int, char*[])
{
  // One voxel: inside -0.5, its neighbours (diagonals too) 0.5, then 1.5...
  auto mask = MakeMask(9, 9, 9);
  Labels(mask)[4 + 9 * (4 + 9 * 4)] = 3;
  vtkNew<vtkPeelFeatureField> field;
  field->SetMask(mask);
  field->SetLabel(3);
  Check(field->Check(mask).empty(), "a one-voxel feature is usable");
  Check(field->GetNumberOfFeatureVoxels() == 1, "one feature voxel");
  Check(FieldAt(field, 4, 4, 4) == -0.5, "inside: -0.5");
  Check(FieldAt(field, 5, 5, 3) == 0.5, "diagonal neighbour: 0.5");
  Check(FieldAt(field, 6, 4, 4) == 1.5, "two voxels off: 1.5");
  Check(FieldAt(field, 0, 0, 0) == 3.5, "four voxels off: 3.5");

  // Random masks on an odd grid against the brute force, each label.
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(5);
  auto noisy = MakeMask(13, 10, 9);
  int* l = Labels(noisy);
  for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
  {
    random->Next();
    // Mostly 0 with sparse blobs of 1 and a slab of 2.
    l[i] = random->GetValue() < 0.04 ? 1 : 0;
    if ((i / 13) % 10 < 3)
    {
      l[i] = 2;
    }
  }
  const uint64_t before = peeltest::HashScalars(noisy);
  field->SetMask(noisy);
  int wrong = 0;
  for (int label : { 1, 2 })
  {
    field->SetLabel(label);
    Check(field->Check(noisy).empty(), "the random mask is usable");
    for (int k = 0; k < 9; ++k)
    {
      for (int j = 0; j < 10; ++j)
      {
        for (int i = 0; i < 13; ++i)
        {
          wrong += FieldAt(field, i, j, k) != Expected(noisy, label, i, j, k);
        }
      }
    }
  }
  Check(
    wrong == 0, "the field equals the brute-force distances (" + std::to_string(wrong) + " off)");
  Check(peeltest::HashScalars(noisy) == before, "the mask is not modified");

  // A small feature in a larger mask: only its box grown by the clamp is
  // computed; everywhere the field equals the brute force too.
  auto sparse = MakeMask(30, 24, 26);
  Labels(sparse)[14 + 30 * (9 + 24 * 17)] = 4;
  Labels(sparse)[15 + 30 * (10 + 24 * 17)] = 4;
  field->SetMask(sparse);
  field->SetLabel(4);
  wrong = 0;
  for (int k = 0; k < 26; ++k)
  {
    for (int j = 0; j < 24; ++j)
    {
      for (int i = 0; i < 30; ++i)
      {
        wrong += FieldAt(field, i, j, k) != Expected(sparse, 4, i, j, k);
      }
    }
  }
  Check(
    wrong == 0, "a small feature: the brute-force distances (" + std::to_string(wrong) + " off)");
  // One row per slice, and one slice: the y and z passes must not mix up
  // their strides (found by PeelFuzz).
  const std::array<std::array<int, 3>, 3> thinDims = { { { 7, 1, 9 }, { 8, 5, 1 }, { 1, 6, 4 } } };
  for (const auto& d : thinDims)
  {
    auto thin = MakeMask(d[0], d[1], d[2]);
    int* t = Labels(thin);
    for (vtkIdType i = 0; i < thin->GetNumberOfPoints(); i += 3)
    {
      t[i] = 5;
    }
    field->SetMask(thin);
    field->SetLabel(5);
    int off = 0;
    for (int k = 0; k < d[2]; ++k)
    {
      for (int j = 0; j < d[1]; ++j)
      {
        for (int i = 0; i < d[0]; ++i)
        {
          off += FieldAt(field, i, j, k) != Expected(thin, 5, i, j, k);
        }
      }
    }
    Check(off == 0,
      "a mask of " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
        std::to_string(d[2]) + ": the brute-force distances (" + std::to_string(off) + " off)");
  }
  field->SetMask(sparse);
  field->SetLabel(4);
  int extent[6];
  field->GetFeatureExtent(extent);
  Check(extent[0] == 14 && extent[1] == 15 && extent[2] == 9 && extent[3] == 10 &&
      extent[4] == 17 && extent[5] == 17,
    "the feature's extent");

  // The clamp: far from a one-voxel feature.
  auto large = MakeMask(20, 20, 20);
  Labels(large)[0] = 1;
  field->SetMask(large);
  field->SetLabel(1);
  Check(FieldAt(field, 19, 19, 19) == vtkPeelFeatureField::MaximumDistance - 0.5,
    "clamped at MaximumDistance - 0.5");
  // Changing the mask recomputes the field.
  Labels(large)[19 + 20 * (19 + 20 * 19)] = 1;
  large->Modified();
  Check(FieldAt(field, 19, 19, 19) == -0.5, "a modified mask is read again");

  // Errors.
  Check(
    field->Check(MakeMask(20, 20, 21)).find("another grid") != std::string::npos, "another grid");
  field->SetLabel(7);
  Check(field->Check(large).find("no voxel of label 7") != std::string::npos, "no voxel");
  Check(field->GetField() == nullptr, "no field without the label");
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(4, 4, 4);
  floats->AllocateScalars(VTK_FLOAT, 1);
  field->SetMask(floats);
  Check(field->Check(nullptr).find("must be integers") != std::string::npos, "float labels");
  field->SetMask(nullptr);
  Check(field->Check(nullptr) == "no feature mask is set", "no mask");

  // The shared rule of thesis Eq. 3.5.
  using vtkPeelMath::FeatureAlignedRegion;
  Check(FeatureAlignedRegion(vtkPeelMath::Flap, true, true) == vtkPeelMath::Untouched,
    "the feature is never displaced");
  Check(FeatureAlignedRegion(vtkPeelMath::Vacated, true, false) == vtkPeelMath::Untouched,
    "the feature is never cut away");
  Check(FeatureAlignedRegion(vtkPeelMath::Flap, false, true) == vtkPeelMath::Vacated,
    "displaced feature material is empty");
  Check(FeatureAlignedRegion(vtkPeelMath::FlapOver, false, true) == vtkPeelMath::Untouched,
    "over untouched material, what lies below shows");
  Check(FeatureAlignedRegion(vtkPeelMath::Untouched, false, true) == vtkPeelMath::Untouched &&
      FeatureAlignedRegion(vtkPeelMath::Vacated, false, true) == vtkPeelMath::Vacated &&
      FeatureAlignedRegion(vtkPeelMath::Flap, false, false) == vtkPeelMath::Flap,
    "elsewhere the template decides");
  return peeltest::Result();
}
