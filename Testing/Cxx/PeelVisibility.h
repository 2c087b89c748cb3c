// How much of a feature a peel reveals: the feature is rendered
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

#include <algorithm>
#include <cstdlib>

namespace peeltest
{
/// The value the feature's voxels take in the marked volume; the volume's
/// own values are mapped to [0, TissueTop].
constexpr double FeatureMark = 400.0;
constexpr double TissueTop = 200.0;

/**
 * A float copy of the volume, its values mapped to [0, TissueTop], whose
 * voxels of the label read FeatureMark. Interpolated between a feature
 * voxel and any other, a sample reads more than TissueTop where the
 * feature voxel has the larger weight: about where the mapper's smooth
 * feature surface (vtkPeelFeatureField) lies.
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
  const double scale = range[1] > range[0] ? TissueTop / (range[1] - range[0]) : 0.0;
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
 * The marked volume's property: the given functions (defined over [0, 255],
 * the volume's range mapped there) on [0, TissueTop]; transparent from
 * there to 300, so that samples mixing the feature with its neighbours add
 * no tissue colour; pure green and opaque from 300 up (the feature);
 * unshaded, so that the feature's colour is exact. With alone, everything
 * below 300 is transparent: the feature rendered alone.
 */
inline void ApplyMarkedProperty(vtkVolumeProperty* property, vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity, bool alone)
{
  vtkNew<vtkColorTransferFunction> c;
  vtkNew<vtkPiecewiseFunction> o;
  for (int i = 0; i <= 255; ++i)
  {
    const double v = i * TissueTop / 255.0;
    double rgb[3];
    color->GetColor(i, rgb);
    c->AddRGBPoint(v, rgb[0], rgb[1], rgb[2]);
    o->AddPoint(v, alone ? 0.0 : opacity->GetValue(i));
  }
  c->AddRGBPoint(TissueTop + 1.0, 0.0, 1.0, 0.0);
  c->AddRGBPoint(FeatureMark, 0.0, 1.0, 0.0);
  o->AddPoint(TissueTop + 1.0, 0.0);
  o->AddPoint(299.0, 0.0);
  o->AddPoint(300.0, 1.0);
  o->AddPoint(FeatureMark, 1.0);
  property->SetColor(c);
  property->SetScalarOpacity(o);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
}

/**
 * Whether an 8-bit RGB pixel shows the feature: its green exceeds its red
 * and blue by at least half the range. Pure green where nothing lies in
 * front; material in front that occludes it (the tissue colours are red,
 * yellow and grey) takes the green away.
 */
inline bool IsFeaturePixel(const unsigned char* rgb)
{
  return int(rgb[1]) - std::max(int(rgb[0]), int(rgb[2])) >= 128;
}

/// Footprint pixels (feature colour in alone) and how many of them show
/// the feature in peeled; the same for the footprint's interior (pixels
/// whose four neighbours are in the footprint too), which leaves out the
/// silhouette, where the mapper's smooth feature surface and the marked
/// volume's can disagree by a fraction of a voxel.
struct Visibility
{
  vtkIdType Footprint = 0;
  vtkIdType Visible = 0;
  vtkIdType Interior = 0;
  vtkIdType InteriorVisible = 0;
  double Fraction() const
  {
    return this->Footprint ? double(this->Visible) / this->Footprint : 0.0;
  }
  double InteriorFraction() const
  {
    return this->Interior ? double(this->InteriorVisible) / this->Interior : 0.0;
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
  int dims[3];
  alone->GetDimensions(dims);
  auto inFootprint = [&](int x, int y)
  {
    return x >= 0 && y >= 0 && x < dims[0] && y < dims[1] &&
      IsFeaturePixel(a->GetPointer((x + static_cast<vtkIdType>(y) * dims[0]) * na));
  };
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      if (inFootprint(x, y))
      {
        const bool shown =
          IsFeaturePixel(p->GetPointer((x + static_cast<vtkIdType>(y) * dims[0]) * np));
        ++v.Footprint;
        v.Visible += shown;
        if (inFootprint(x - 1, y) && inFootprint(x + 1, y) && inFootprint(x, y - 1) &&
          inFootprint(x, y + 1))
        {
          ++v.Interior;
          v.InteriorVisible += shown;
        }
      }
    }
  }
  return v;
}
}

#endif
