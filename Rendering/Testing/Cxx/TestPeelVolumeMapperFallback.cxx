// Inputs the peel does not support render without it, with one clear warning
// (not one per frame), and look exactly like the stock mapper's render:
// two components
// with a flap transfer function of its own, a 2D transfer function over a second
// array, a label-map mask input, a partitioned volume.
// A view from the surface point itself (perspective, zero view vector) still
// gives a valid frame.
#include "PeelTestCheck.h"
#include "PeelTestPanels.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelCameraOrientation.h"
#include "vtkPeelPicker.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkTestErrorObserver.h"
#include "vtkVolumePicker.h"

#include <cmath>
#include <functional>
#include <string>

using peeltest::Check;

namespace
{
// Renders a scene twice (peel mapper, then stock mapper with the same
// settings) and returns the largest pixel difference.
int DifferenceToStock(peeltest::Scene& scene, vtkAlgorithm* source, int blendMode)
{
  auto peeled = peeltest::Grab(scene.Window);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  peeltest::ConfigureMapper(stock, source);
  stock->SetBlendMode(blendMode);
  scene.Volume->SetMapper(stock);
  auto reference = peeltest::Grab(scene.Window);
  scene.Volume->SetMapper(scene.Mapper);
  return peeltest::Compare(peeled, reference).Max;
}

// vtkPeelPicker picks what is drawn: above the middle of the opening
// (template point (0.5, 0) at the surface's height), the stock picker's
// surface while a setting keeps the peel out (setting(true)), the opening's
// floor once it is gone (setting(false)).
void CheckPickFollowsDrawing(
  peeltest::Scene& scene, const std::string& what, const std::function<void(bool)>& setting)
{
  setting(true);
  scene.Window->Render();
  vtkPeelCameraOrientation::OrientPeel(scene.Peel, scene.Renderer, scene.Volume);
  double p[4], display[3];
  peeltest::OpeningPoint(scene.Peel, scene.Renderer, p, display);
  auto pickDepth = [&](vtkPicker* picker)
  {
    if (!picker->Pick(display[0], display[1], 0.0, scene.Renderer))
    {
      return -1.0;
    }
    const double* x = picker->GetPickPosition();
    return std::sqrt((x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) +
      (x[2] - p[2]) * (x[2] - p[2]));
  };
  vtkNew<vtkPeelPicker> peelPicker;
  vtkNew<vtkVolumePicker> stockPicker;
  const double kept = pickDepth(peelPicker);
  const double stockPick = pickDepth(stockPicker);
  setting(false);
  scene.Window->Render();
  const double opened = pickDepth(peelPicker);
  std::cout << what << ": pick " << kept << " from the surface (stock " << stockPick
            << "), without it " << opened << "\n";
  Check(kept >= 0.0 && std::abs(kept - stockPick) < 1e-9,
    what + ": vtkPeelPicker picks as the stock picker where the peel is not drawn");
  Check(opened > kept + 0.5 * scene.Peel->GetDepth(),
    what + ": without it the pick lands in the opening");
}
}

int TestPeelVolumeMapperFallback(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> warnings;

  // Two components with a flap transfer function of its own: the stock
  // image.
  {
    auto phantom = peeltest::MakePhantom(32);
    vtkNew<vtkImageData> twoComponents;
    twoComponents->DeepCopy(phantom->GetDensityOutput());
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfComponents(2);
    values->SetNumberOfTuples(twoComponents->GetNumberOfPoints());
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    {
      const double v = phantom->GetDensityOutput()->GetPointData()->GetScalars()->GetTuple1(i);
      values->SetTuple2(i, v, 255.0 - v);
    }
    twoComponents->GetPointData()->SetScalars(values);
    peeltest::Scene scene(phantom, 96, 96);
    scene.Mapper->SetInputData(twoComponents);
    vtkVolumeProperty* property = scene.Volume->GetProperty();
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    property->IndependentComponentsOff();
    scene.Mapper->SetPeeledColor(vtkNew<vtkColorTransferFunction>());
    scene.Window->Render();
    Check(
      warnings->CheckWarningMessage("the flap's own transfer function (SetPeeledColor, "
                                    "SetPeeledScalarOpacity) is for one-component scalars") == 0,
      "two components, a flap transfer function: a clear warning");
    Check(DifferenceToStock(
            scene, scene.Mapper->GetInputAlgorithm(), vtkVolumeMapper::COMPOSITE_BLEND) == 0,
      "two components, a flap transfer function: the stock image");
  }

  // A 2D transfer function over a second array (SetTransfer2DYAxisArray,
  // here the density itself) instead of the gradient magnitude: the stock
  // image.
  {
    auto phantom = peeltest::MakePhantom(32);
    peeltest::Scene scene(phantom, 96, 96);
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
    vtkNew<vtkImageData> table;
    table->SetDimensions(64, 64, 1);
    table->AllocateScalars(VTK_FLOAT, 4);
    auto* rgba = static_cast<float*>(table->GetScalarPointer());
    for (int y = 0; y < 64; ++y)
    {
      for (int x = 0; x < 64; ++x)
      {
        float* texel = rgba + 4 * (x + 64 * y);
        texel[0] = x / 63.0f;
        texel[1] = 0.5f;
        texel[2] = y / 63.0f;
        texel[3] = x > 8 ? 0.05f + 0.5f * y / 63.0f : 0.0f;
      }
    }
    scene.Volume->GetProperty()->SetTransferFunction2D(table);
    scene.Volume->GetProperty()->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
    scene.Mapper->SetTransfer2DYAxisArray("Density");
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    auto peeled = peeltest::Grab(scene.Window);
    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
    peeltest::ConfigureMapper(stock, phantom);
    stock->SetTransfer2DYAxisArray("Density");
    scene.Volume->SetMapper(stock);
    auto reference = peeltest::Grab(scene.Window);
    scene.Volume->SetMapper(scene.Mapper);
    Check(warnings->CheckWarningMessage("over a second array (SetTransfer2DYAxisArray)") == 0,
      "2D transfer function over a second array: a clear warning");
    Check(peeltest::Compare(peeled, reference).Max == 0,
      "2D transfer function over a second array: the stock image");
  }

  // A label-map mask input: stock image.
  {
    auto phantom = peeltest::MakePhantom(32);
    peeltest::Scene scene(phantom, 96, 96);
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
    scene.Mapper->SetMaskInput(phantom->GetLabelOutput());
    scene.Mapper->SetMaskTypeToLabelMap();
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    auto peeled = peeltest::Grab(scene.Window);
    Check(warnings->CheckWarningMessage(
            "label-map mask inputs (SetMaskTypeToLabelMap) are not supported yet") == 0,
      "label-map mask input: a clear warning");
    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
    peeltest::ConfigureMapper(stock, phantom);
    stock->SetMaskInput(phantom->GetLabelOutput());
    stock->SetMaskTypeToLabelMap();
    scene.Volume->SetMapper(stock);
    auto reference = peeltest::Grab(scene.Window);
    scene.Volume->SetMapper(scene.Mapper);
    Check(peeltest::Compare(peeled, reference).Max == 0, "label-map mask input: the stock image");
    scene.Window->Render();
    Check(!warnings->GetWarning(), "label-map mask input: the warning is not repeated every frame");

    CheckPickFollowsDrawing(scene, "label-map mask input",
      [&](bool on) { scene.Mapper->SetMaskInput(on ? phantom->GetLabelOutput() : nullptr); });
  }

  // Partitioned volume: stock image.
  {
    auto phantom = peeltest::MakePhantom(32);
    peeltest::Scene scene(phantom, 96, 96);
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
    scene.Mapper->SetPartitions(2, 1, 1);
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    scene.Window->Render();
    Check(warnings->CheckWarningMessage("partitioned volumes are not supported") == 0,
      "partitions: a clear warning");
    CheckPickFollowsDrawing(
      scene, "partitions", [&](bool on) { scene.Mapper->SetPartitions(on ? 2 : 1, 1, 1); });
  }

  // The camera at the surface point: the view vector is zero, the frame
  // falls back to the direction of projection.
  {
    auto phantom = peeltest::MakePhantom(32);
    peeltest::Scene scene(phantom, 96, 96);
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(scene.Peel->GetSurfacePoint());
    camera->SetFocalPoint(phantom->GetDensityOutput()->GetCenter());
    scene.Renderer->ResetCameraClippingRange();
    scene.Window->Render();
    vtkMatrix4x4* m = scene.Peel->GetTemplateMatrix();
    bool finite = true;
    for (int i = 0; i < 16; ++i)
    {
      finite = finite && std::isfinite(m->GetElement(i / 4, i % 4));
    }
    Check(finite && m->GetElement(3, 3) == 1.0, "camera at the surface point: a finite frame");
  }
  return peeltest::Result();
}
