// How much of a feature a peel reveals (issue 5): the feature is rendered
// in an opaque, distinct colour (pure green, unshaded) inside the volume;
// its footprint is the set of pixels where it shows when rendered alone
// (everything else transparent); the visible fraction is the share of the
// footprint's pixels that show the feature's colour in the peeled render.
// Shared by TestPeelFeaturePlacement and BenchPeelFeaturePlacement.
#ifndef PeelVisibility_h
#define PeelVisibility_h

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <cstdlib>

namespace peeltest
{
/// The value the feature's voxels take in the marked volume.
constexpr double FeatureMark = 400.0;

/**
 * A float copy of the volume whose voxels of the label read FeatureMark
 * (above every other value: scalars are first mapped to [0, 255]).
 */
inline vtkSmartPointer<vtkImageData> MakeMarkedVolume(
  vtkImageData* volume, vtkImageData* labels, int label)
{
  auto marked = vtkSmartPointer<vtkImageData>::New();
  marked->CopyStructure(volume);
  vtkNew<vtkFloatArray> values;
  values->SetName("Marked");
  values->SetNumberOfTuples(volume->GetNumberOfPoints());
  vtkDataArray* in = volume->GetPointData()->GetScalars();
  vtkDataArray* l = labels->GetPointData()->GetScalars();
  double range[2];
  in->GetRange(range, 0);
  const double scale = range[1] > range[0] ? 255.0 / (range[1] - range[0]) : 0.0;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i,
      static_cast<float>(l->GetComponent(i, 0) == label
          ? FeatureMark
          : (in->GetComponent(i, 0) - range[0]) * scale));
  }
  marked->GetPointData()->SetScalars(values);
  return marked;
}

/**
 * The marked volume's property: the given functions over [0, 255] (the
 * volume's range mapped there), pure green and opaque from 300 up (the
 * feature), transparent in between, unshaded so that the feature's colour
 * is exact. With alone, everything below 300 is transparent: the feature
 * rendered alone.
 */
inline void ApplyMarkedProperty(vtkVolumeProperty* property, vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, bool alone)
{
  vtkNew<vtkColorTransferFunction> c;
  vtkNew<vtkPiecewiseFunction> o;
  double range[2] = { 0.0, 255.0 };
  for (int i = 0; i <= 255; ++i)
  {
    const double v = range[0] + i;
    double rgb[3];
    color->GetColor(v, rgb);
    c->AddRGBPoint(v, rgb[0], rgb[1], rgb[2]);
    o->AddPoint(v, alone ? 0.0 : opacity->GetValue(v));
  }
  // Between the volume's values and the feature's, transparent: samples
  // that interpolate across the feature's boundary add no other colour.
  c->AddRGBPoint(256.0, 0.0, 1.0, 0.0);
  c->AddRGBPoint(FeatureMark, 0.0, 1.0, 0.0);
  o->AddPoint(256.0, 0.0);
  o->AddPoint(299.99, 0.0);
  o->AddPoint(300.0, 1.0);
  o->AddPoint(FeatureMark, 1.0);
  property->SetColor(c);
  property->SetScalarOpacity(o);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
}

/// Whether an 8-bit RGB pixel shows the feature's pure green.
inline bool IsFeaturePixel(const unsigned char* rgb)
{
  return rgb[1] >= 230 && rgb[0] <= 25 && rgb[2] <= 25;
}

/// Footprint pixels (feature colour in alone) and how many of them show
/// the feature in peeled.
struct Visibility
{
  vtkIdType Footprint = 0;
  vtkIdType Visible = 0;
  double Fraction() const
  {
    return this->Footprint ? double(this->Visible) / this->Footprint : 0.0;
  }
};

inline Visibility MeasureVisibility(vtkImageData* alone, vtkImageData* peeled)
{
  Visibility v;
  auto* a = vtkUnsignedCharArray::SafeDownCast(alone->GetPointData()->GetScalars());
  auto* p = vtkUnsignedCharArray::SafeDownCast(peeled->GetPointData()->GetScalars());
  if (!a || !p || a->GetNumberOfTuples() != p->GetNumberOfTuples())
  {
    return v;
  }
  const int na = a->GetNumberOfComponents(), np = p->GetNumberOfComponents();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    if (IsFeaturePixel(a->GetPointer(i * na)))
    {
      ++v.Footprint;
      v.Visible += IsFeaturePixel(p->GetPointer(i * np));
    }
  }
  return v;
}
}

#endif
