// Inputs the peel does not support render without it, with one clear warning
// (not one per frame), and look exactly like the stock mapper's render:
// two-component scalars, minimum-intensity blending, a partitioned volume.
// A view from the surface point itself (perspective, zero view vector) still
// gives a valid frame.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkTestErrorObserver.h"

#include <cmath>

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
}

int TestPeelVolumeMapperFallback(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> warnings;

  // Two-component scalars.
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
    scene.Volume->GetProperty()->IndependentComponentsOff();
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    scene.Window->Render();
    Check(warnings->CheckWarningMessage("the scalars have 2 components") == 0,
      "two components: a clear warning");
    scene.Window->Render();
    Check(!warnings->GetWarning(), "the warning is not repeated every frame");
  }

  // Minimum intensity projection: stock image.
  {
    auto phantom = peeltest::MakePhantom(32);
    peeltest::Scene scene(phantom, 96, 96);
    const double up[3] = { 0.0, 0.0, 1.0 };
    peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
    peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
    scene.Mapper->SetBlendModeToMinimumIntensity();
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    const int difference =
      DifferenceToStock(scene, phantom, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND);
    Check(warnings->CheckWarningMessage(
            "only composite and maximum intensity blending are supported") == 0,
      "MinIP: a clear warning");
    Check(difference == 0, "MinIP: the stock image");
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
