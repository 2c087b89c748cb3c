// libFuzzer target for PeelAway's filters. The input is decoded
// into the parameters of a vtkPeelTemplateSource and of a vtkPeelDeformFilter
// run: a small volume (1 to 12 points per axis) of any scalar type with any
// values (NaN and infinities included), any origin, spacing and extent, a
// vtkPeel in Fixed mode with any matrix or in ViewDependent mode with any
// placement and view (ScreenAligned too), any angle, subdivision and empty
// value, and sometimes a feature mask (any image, or labels on the volume's
// grid) with Feature alignment. Nothing here
// may crash, hang or trip a sanitizer: bad input must end in vtkErrorMacro.
// The outputs are checked too (the template's regions and displacements, the
// deformed volume's size and the values it may hold).
#include "PeelFuzzCheck.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelFeatureField.h"
#include "vtkPeelTemplateSource.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

namespace
{
// Special doubles that bad input is made of.
double SpecialDouble(FuzzedDataProvider& in)
{
  static const double specials[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, -1e-300, 1e300, -1e300,
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
    std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 90.0, 180.0,
    360.0, -90.0, 1e9, -1e9, 4096.0, 2147483648.0, -2147483649.0 };
  return specials[in.ConsumeIntegralInRange<size_t>(0, sizeof(specials) / sizeof(specials[0]) - 1)];
}

// A double: mostly moderate values, sometimes special ones or raw bits.
double ConsumeDouble(FuzzedDataProvider& in, double lo, double hi)
{
  switch (in.ConsumeIntegralInRange<int>(0, 3))
  {
    case 0:
      return SpecialDouble(in);
    case 1:
    {
      const uint64_t bits = in.ConsumeIntegral<uint64_t>();
      double v;
      std::memcpy(&v, &bits, sizeof(v));
      return v;
    }
    default:
      return lo + (hi - lo) * in.ConsumeProbability<double>();
  }
}

// An int: mostly small, sometimes extreme.
int ConsumeInt(FuzzedDataProvider& in, int lo, int hi)
{
  if (in.ConsumeIntegralInRange<int>(0, 7) == 0)
  {
    static const int specials[] = { std::numeric_limits<int>::min(),
      std::numeric_limits<int>::max(), -1, 0, 1, 1 << 20, -(1 << 20), 1 << 30 };
    return specials[in.ConsumeIntegralInRange<int>(0, 7)];
  }
  return in.ConsumeIntegralInRange<int>(lo, hi);
}

// Template resolution: any ints (the source clamps them to [2, 512]), kept
// to at most 2^18 points after clamping so that one run stays fast.
void ConsumeResolution(FuzzedDataProvider& in, int r[3], int small)
{
  long long points = 1;
  for (int axis = 0; axis < 3; ++axis)
  {
    r[axis] = ConsumeInt(in, -2, small);
    const int clamped = std::min(std::max(r[axis], 2), 512);
    if (points * clamped > (1 << 18))
    {
      r[axis] = 2;
      points *= 2;
    }
    else
    {
      points *= clamped;
    }
  }
}

void FuzzTemplateSource(FuzzedDataProvider& in)
{
  vtkNew<vtkPeelTemplateSource> source;
  int r[3];
  ConsumeResolution(in, r, 40);
  source->SetResolution(r);
  source->SetAngle(ConsumeDouble(in, -360.0, 360.0));
  source->SetThesisRegions(in.ConsumeBool());
  if (in.ConsumeBool())
  {
    source->SetTemplateTypeToCurl();
    source->SetCurlFraction(ConsumeDouble(in, -1.0, 2.0));
  }
  source->Update();
  vtkImageData* image = source->GetOutput();
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  PEEL_FUZZ_CHECK(values && values->GetNumberOfComponents() == 4);
  const int* res = source->GetResolution();
  PEEL_FUZZ_CHECK(values->GetNumberOfTuples() == static_cast<vtkIdType>(res[0]) * res[1] * res[2]);
  PEEL_FUZZ_CHECK(source->GetAngle() >= 0.0 && source->GetAngle() <= 180.0);
  const float* v = values->GetPointer(0);
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id, v += 4)
  {
    // Rigid: |D| = |R^-1 u - u| <= 2 |u| <= 2 sqrt(3). Curl: the source's
    // x is an angle over kappa (at most (pi + kappa / 2) / kappa), its z at
    // most 3.
    const double kappa = source->GetCurlFraction() * source->GetAngle() * 3.14159265358979 / 180.0;
    const double bound = source->GetTemplateType() == vtkPeelTemplateSource::Curl && kappa > 0.0
      ? 4.0 + (3.2 + 0.5 * kappa) / kappa
      : 4.0;
    PEEL_FUZZ_CHECK(std::abs(v[0]) <= bound && std::abs(v[1]) <= 4.0f && std::abs(v[2]) <= 4.0f);
    PEEL_FUZZ_CHECK(v[3] == 0.0f || v[3] == 1.0f || v[3] == 2.0f || v[3] == 3.0f);
    PEEL_FUZZ_CHECK(!(source->GetThesisRegions() && v[3] == 3.0f));
  }
}

// Fills an array of the given type with fuzzed values.
template <typename T>
void FillValues(FuzzedDataProvider& in, T* data, vtkIdType n)
{
  for (vtkIdType id = 0; id < n; ++id)
  {
    if constexpr (std::is_integral<T>::value)
    {
      data[id] = in.ConsumeIntegral<T>();
    }
    else
    {
      data[id] = static_cast<T>(ConsumeDouble(in, -1000.0, 1000.0));
    }
  }
}

vtkSmartPointer<vtkImageData> ConsumeVolume(FuzzedDataProvider& in)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  int extent[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const int n = in.ConsumeIntegralInRange<int>(1, 12);
    // Mostly at 0, sometimes far from it (large extents overflow naive int
    // arithmetic).
    const int start = in.ConsumeIntegralInRange<int>(0, 3) == 0 ? ConsumeInt(in, -20, 20) / 2 : 0;
    extent[2 * axis] = start;
    extent[2 * axis + 1] = start > std::numeric_limits<int>::max() - n ? start : start + n - 1;
  }
  image->SetExtent(extent);
  double origin[3], spacing[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    origin[axis] = in.ConsumeBool() ? 0.0 : ConsumeDouble(in, -100.0, 100.0);
    spacing[axis] = in.ConsumeBool() ? 1.0 : ConsumeDouble(in, -2.0, 4.0);
  }
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  const int kind = in.ConsumeIntegralInRange<int>(0, 9);
  if (kind == 9)
  {
    return image; // no scalars at all
  }
  static const int types[] = { VTK_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT, VTK_INT,
    VTK_UNSIGNED_INT, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG, VTK_FLOAT };
  const int type = in.ConsumeBool() ? VTK_DOUBLE : types[kind];
  const int components = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? 2 : 1;
  vtkSmartPointer<vtkDataArray> array;
  array.TakeReference(vtkDataArray::CreateDataArray(type));
  array->SetNumberOfComponents(components);
  // Sometimes fewer tuples than points: a malformed image.
  vtkIdType tuples = image->GetNumberOfPoints();
  if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
  {
    tuples = in.ConsumeIntegralInRange<vtkIdType>(0, tuples);
  }
  array->SetNumberOfTuples(tuples);
  const vtkIdType n = tuples * components;
  switch (type)
  {
    vtkTemplateMacro(FillValues(in, static_cast<VTK_TT*>(array->GetVoidPointer(0)), n));
  }
  if (in.ConsumeBool())
  {
    array->SetName("f");
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

void ConsumePeel(FuzzedDataProvider& in, vtkPeel* peel)
{
  int r[3];
  ConsumeResolution(in, r, 12);
  peel->SetTemplateResolution(r[0], r[1], r[2]);
  peel->SetAngle(ConsumeDouble(in, -10.0, 200.0));
  peel->SetThesisRegions(in.ConsumeBool());
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
  {
    peel->SetTemplateTypeToCurl();
    peel->SetCurlFraction(ConsumeDouble(in, 0.0, 1.0));
  }
  if (in.ConsumeBool())
  {
    peel->SetOrientationMode(ConsumeInt(in, 0, 1));
    vtkNew<vtkMatrix4x4> m;
    const int rows = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? 4 : 3;
    for (int row = 0; row < rows; ++row)
    {
      for (int col = 0; col < 4; ++col)
      {
        m->SetElement(row, col, ConsumeDouble(in, -20.0, 20.0));
      }
    }
    peel->SetTemplateMatrix(m);
    if (in.ConsumeBool())
    {
      peel->SetTemplateMatrix(nullptr);
    }
  }
  else
  {
    peel->SetOrientationModeToViewDependent();
    peel->SetSurfacePoint(
      ConsumeDouble(in, -5.0, 15.0), ConsumeDouble(in, -5.0, 15.0), ConsumeDouble(in, -5.0, 15.0));
    peel->SetNormal(
      ConsumeDouble(in, -1.0, 1.0), ConsumeDouble(in, -1.0, 1.0), ConsumeDouble(in, -1.0, 1.0));
    peel->SetHalfExtents(
      ConsumeDouble(in, 0.0, 10.0), ConsumeDouble(in, 0.0, 10.0), ConsumeDouble(in, 0.0, 10.0));
    peel->SetDepth(ConsumeDouble(in, -5.0, 10.0));
  }
  // One or more views (the previous x axis is kept across views); some
  // screen-aligned, with a camera right vector.
  const int views = in.ConsumeIntegralInRange<int>(0, 3);
  for (int i = 0; i < views; ++i)
  {
    const double v[3] = { ConsumeDouble(in, -1.0, 1.0), ConsumeDouble(in, -1.0, 1.0),
      ConsumeDouble(in, -1.0, 1.0) };
    if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
    {
      const double right[3] = { ConsumeDouble(in, -1.0, 1.0), ConsumeDouble(in, -1.0, 1.0),
        ConsumeDouble(in, -1.0, 1.0) };
      peel->SetOrientationModeToScreenAligned();
      peel->UpdateTemplateMatrix(v, right);
    }
    else
    {
      peel->UpdateTemplateMatrix(v);
    }
  }
  double bounds[6];
  peel->GetTemplateBounds(bounds);
}

void FuzzDeformFilter(FuzzedDataProvider& in)
{
  vtkSmartPointer<vtkImageData> volume = ConsumeVolume(in);
  vtkNew<vtkPeelDeformFilter> filter;
  filter->SetInputData(volume);
  vtkNew<vtkPeel> peel, second;
  if (in.ConsumeIntegralInRange<int>(0, 7) != 0)
  {
    ConsumePeel(in, peel);
    filter->SetPeel(peel);
  }
  // Sometimes a second peel on top (vtkPeelStack's order).
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
  {
    ConsumePeel(in, second);
    filter->AddPeel(second);
  }
  // Outputs of at most 2^18 points keep each run fast; larger ones must be
  // rejected with an error.
  filter->SetMaximumNumberOfPoints(vtkIdType(1) << 18);
  filter->SetSubdivision(ConsumeInt(in, 1, 3));
  filter->SetEmptyValue(in.ConsumeBool() ? std::nan("") : ConsumeDouble(in, -10.0, 10.0));
  filter->SetSmoothRegions(in.ConsumeBool());
  vtkNew<vtkPiecewiseFunction> opacity;
  if (in.ConsumeBool())
  {
    const int points = in.ConsumeIntegralInRange<int>(0, 4);
    for (int i = 0; i < points; ++i)
    {
      opacity->AddPoint(ConsumeDouble(in, -100.0, 100.0), ConsumeDouble(in, 0.0, 1.0));
    }
    filter->SetScalarOpacity(opacity);
  }
  // Sometimes a feature mask: on the volume's grid (integer labels of any
  // type) or any other image, aligned with the feature or not.
  vtkSmartPointer<vtkImageData> mask;
  int label = 0;
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
  {
    mask = ConsumeVolume(in);
    if (in.ConsumeBool() && mask->GetPointData()->GetScalars())
    {
      // The volume's grid, with the mask's values as far as they go.
      auto onGrid = vtkSmartPointer<vtkImageData>::New();
      onGrid->CopyStructure(volume);
      vtkSmartPointer<vtkDataArray> labels;
      labels.TakeReference(mask->GetPointData()->GetScalars()->NewInstance());
      labels->SetNumberOfTuples(onGrid->GetNumberOfPoints());
      vtkDataArray* from = mask->GetPointData()->GetScalars();
      for (vtkIdType id = 0; id < labels->GetNumberOfTuples(); ++id)
      {
        const vtkIdType n = from->GetNumberOfTuples();
        labels->SetComponent(id, 0, n ? from->GetComponent(id % n, 0) : 0.0);
      }
      onGrid->GetPointData()->SetScalars(labels);
      mask = onGrid;
    }
    label = ConsumeInt(in, -2, 4);
    filter->SetFeatureMask(mask);
    filter->SetFeatureLabel(label);
    filter->SetAlignment(ConsumeInt(in, 0, 1));
    // The field's values are the encoded signed distances (v / 16 - 8,
    // half-integers in [-5.5, 5.5]), negative exactly on the label's voxels.
    vtkNew<vtkPeelFeatureField> field;
    field->SetMask(mask);
    field->SetLabel(label);
    vtkImageData* f = field->GetField();
    if (f)
    {
      auto* codes = vtkUnsignedCharArray::SafeDownCast(f->GetPointData()->GetScalars());
      vtkDataArray* labels = mask->GetPointData()->GetScalars();
      PEEL_FUZZ_CHECK(codes && codes->GetNumberOfTuples() == mask->GetNumberOfPoints());
      vtkIdType inside = 0;
      for (vtkIdType id = 0; id < codes->GetNumberOfTuples(); ++id)
      {
        const int v = codes->GetValue(id);
        PEEL_FUZZ_CHECK(v >= 40 && v <= 216 && v % 16 == 8);
        PEEL_FUZZ_CHECK((v < 128) == (labels->GetComponent(id, 0) == label));
        inside += v < 128;
      }
      PEEL_FUZZ_CHECK(inside == field->GetNumberOfFeatureVoxels() && inside > 0);
    }
  }
  // Run twice, the second time after a change of view (a new matrix).
  const int runs = in.ConsumeBool() ? 2 : 1;
  for (int run = 0; run < runs; ++run)
  {
    filter->Update();
    vtkImageData* output = filter->GetOutput();
    vtkDataArray* scalars = output->GetPointData()->GetScalars();
    if (scalars)
    {
      PEEL_FUZZ_CHECK(scalars->GetDataType() == VTK_FLOAT);
      PEEL_FUZZ_CHECK(scalars->GetNumberOfTuples() == output->GetNumberOfPoints());
      PEEL_FUZZ_CHECK(
        output->GetNumberOfPoints() <= std::max(filter->GetMaximumNumberOfPoints(),
                                         volume->GetNumberOfPoints() * filter->GetSubdivision() *
                                           filter->GetSubdivision() * filter->GetSubdivision()));
    }
    if (run + 1 < runs)
    {
      const double v[3] = { ConsumeDouble(in, -1.0, 1.0), ConsumeDouble(in, -1.0, 1.0),
        ConsumeDouble(in, -1.0, 1.0) };
      peel->UpdateTemplateMatrix(v);
      peel->SetAngle(ConsumeDouble(in, 0.0, 180.0));
    }
  }
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // Bad input is expected to give vtkErrorMacro; do not print each one.
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool())
  {
    FuzzTemplateSource(in);
  }
  else
  {
    FuzzDeformFilter(in);
  }
  return 0;
}
