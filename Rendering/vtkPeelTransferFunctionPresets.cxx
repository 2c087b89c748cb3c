#include "vtkPeelTransferFunctionPresets.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

vtkStandardNewMacro(vtkPeelTransferFunctionPresets);

namespace
{
struct ColorNode
{
  double Value, R, G, B;
};
struct OpacityNode
{
  double Value, Alpha;
};

// Densities of vtkPeelPhantomSource: skin 180, fat 70, muscle 120, bone 250,
// interior 90, feature 200.
const ColorNode PhantomColors[] = { { 0, 0, 0, 0 }, { 70, 0.9, 0.8, 0.3 }, { 90, 0.6, 0.6, 0.6 },
  { 120, 0.8, 0.25, 0.2 }, { 180, 0.95, 0.7, 0.6 }, { 200, 0.2, 0.8, 0.3 },
  { 250, 1.0, 1.0, 0.95 } };
const ColorNode PeeledColors[] = { { 0, 0, 0, 0 }, { 70, 0.3, 0.8, 0.9 }, { 90, 0.5, 0.6, 0.8 },
  { 120, 0.2, 0.4, 0.9 }, { 180, 0.4, 0.7, 1.0 }, { 200, 0.2, 0.9, 0.8 }, { 250, 0.9, 0.95, 1.0 } };
const OpacityNode PhantomOpacity[] = { { 0, 0.0 }, { 40, 0.0 }, { 70, 0.02 }, { 90, 0.01 },
  { 120, 0.15 }, { 170, 0.6 }, { 200, 0.9 }, { 250, 0.95 }, { 255, 0.95 } };

// T1 MRI, as fractions of the range: air, skin/fat, grey matter, white matter.
const ColorNode MRIColors[] = { { 0.0, 0, 0, 0 }, { 0.2, 0.55, 0.35, 0.3 },
  { 0.45, 0.9, 0.65, 0.55 }, { 0.7, 0.95, 0.85, 0.8 }, { 1.0, 1, 1, 1 } };
const OpacityNode MRIOpacity[] = { { 0.0, 0.0 }, { 0.12, 0.0 }, { 0.25, 0.2 }, { 0.45, 0.5 },
  { 0.7, 0.8 }, { 1.0, 0.9 } };

template <size_t N, size_t M>
void Fill(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity,
  const ColorNode (&colors)[N], const OpacityNode (&alphas)[M], double low, double scale)
{
  color->RemoveAllPoints();
  for (const ColorNode& c : colors)
  {
    color->AddRGBPoint(low + c.Value * scale, c.R, c.G, c.B);
  }
  opacity->RemoveAllPoints();
  for (const OpacityNode& o : alphas)
  {
    opacity->AddPoint(low + o.Value * scale, o.Alpha);
  }
}

void Apply(
  vtkVolumeProperty* property, vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
}
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunctionPresets::FillPhantom(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  Fill(color, opacity, PhantomColors, PhantomOpacity, 0.0, 1.0);
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunctionPresets::FillPhantomPeeled(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
{
  Fill(color, opacity, PeeledColors, PhantomOpacity, 0.0, 1.0);
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunctionPresets::ApplyPhantom(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  FillPhantom(color, opacity);
  Apply(property, color, opacity);
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunctionPresets::ApplyPhantom2D(
  vtkVolumeProperty* property, const double range[2])
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  FillPhantom(color, opacity);
  constexpr int Columns = 256;
  constexpr int Rows = 64;
  vtkNew<vtkImageData> table;
  table->SetDimensions(Columns, Rows, 1);
  table->AllocateScalars(VTK_FLOAT, 4);
  auto* values = vtkFloatArray::SafeDownCast(table->GetPointData()->GetScalars());
  const auto smoothstep = [](double lo, double hi, double x)
  {
    const double t = std::min(std::max((x - lo) / (hi - lo), 0.0), 1.0);
    return t * t * (3.0 - 2.0 * t);
  };
  for (int j = 0; j < Rows; ++j)
  {
    const double magnitude = (j + 0.5) / Rows;
    const double edge = smoothstep(0.04, 0.3, magnitude);
    const double bright = 0.35 * smoothstep(0.1, 0.6, magnitude);
    for (int i = 0; i < Columns; ++i)
    {
      // The table's columns sample the range at their centres.
      const double v = range[0] + (i + 0.5) / Columns * (range[1] - range[0]);
      double rgb[3];
      color->GetColor(v, rgb);
      float rgba[4];
      for (int c = 0; c < 3; ++c)
      {
        rgba[c] = static_cast<float>(rgb[c] + bright * (1.0 - rgb[c]));
      }
      rgba[3] = static_cast<float>(opacity->GetValue(v) * (1.0 / 6.0 + 5.0 / 6.0 * edge));
      values->SetTypedTuple(static_cast<vtkIdType>(j) * Columns + i, rgba);
    }
  }
  Apply(property, color, opacity);
  property->SetTransferFunction2D(table);
  property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunctionPresets::ApplyMRI(vtkVolumeProperty* property, double low, double high)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  Fill(color, opacity, MRIColors, MRIOpacity, low, high > low ? high - low : 1.0);
  Apply(property, color, opacity);
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunctionPresets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
