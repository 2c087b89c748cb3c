// Automatic placement (thesis §3.2.2 and Alg. 4): from six views
// around the phantom, vtkPeelFeaturePlacement places a screen-aligned peel
// that reveals the inner feature, rendered feature-aligned. The feature is
// marked opaque green (PeelVisibility.h); at least 99% of its footprint
// (its pixels when rendered alone) must show it in the peeled render, with
// either centre (the extremes', the distance transform's). Without the peel
// almost none of it shows (the control). Also: the placement follows the
// camera (AutoUpdate), and bad input gives errors, not a moved peel.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"
#include "PeelVisibility.h"

#include "vtkCommand.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelFeaturePlacement.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cstdio>
#include <vector>

int TestPeelFeaturePlacement(int, char*[])
{
  using peeltest::Check;
  auto phantom = peeltest::MakePhantom(96);
  vtkImageData* labels = phantom->GetLabelOutput();
  auto marked =
    peeltest::MakeMarkedVolume(phantom->GetDensityOutput(), labels, vtkPeelPhantomSource::Feature);

  vtkNew<vtkPeel> peel;
  peel->SetAngle(120.0);
  vtkNew<vtkPeelVolumeMapper> mapper;
  mapper->SetInputData(marked);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);
  mapper->SetPeel(peel);
  mapper->SetFeatureMask(labels);
  mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  mapper->SetAlignmentToFeature();
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> aloneMapper;
  aloneMapper->SetInputData(marked);
  aloneMapper->SetAutoAdjustSampleDistances(0);
  aloneMapper->SetSampleDistance(0.5);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantom(color, opacity);
  vtkNew<vtkVolumeProperty> property, aloneProperty;
  peeltest::ApplyMarkedProperty(property, color, opacity, false);
  peeltest::ApplyMarkedProperty(aloneProperty, color, opacity, true);
  vtkNew<vtkVolume> volume, alone;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  alone->SetMapper(aloneMapper);
  alone->SetProperty(aloneProperty);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 320, 320);

  vtkNew<vtkPeelFeaturePlacement> placement;
  placement->SetFeatureMask(labels);
  placement->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  placement->SetSurfaceImage(marked);
  placement->SetSurfaceValue(20.0); // anything denser than air
  placement->SetPeel(peel);
  placement->SetRenderer(renderer);
  placement->SetProp(volume);
  vtkNew<vtkTest::ErrorObserver> errors;
  for (vtkObject* o : { static_cast<vtkObject*>(placement.Get()), static_cast<vtkObject*>(mapper) })
  {
    o->AddObserver(vtkCommand::ErrorEvent, errors);
    o->AddObserver(vtkCommand::WarningEvent, errors);
  }
  double fb[6];
  placement->GetFeatureBounds(fb);
  const double featureBox = (fb[1] - fb[0]) * (fb[3] - fb[2]) * (fb[5] - fb[4]);

  const double views[6][2] = { { 30, 30 }, { 120, -30 }, { 210, 45 }, { 300, -45 }, { 75, 10 },
    { 165, 60 } };
  std::vector<double> times;
  for (const auto& view : views)
  {
    // The camera framed on the volume (not on the peel's bounds).
    renderer->RemoveAllViewProps();
    renderer->AddVolume(alone);
    peeltest::LookAt(renderer, phantom, view[0], view[1]);
    renderer->GetActiveCamera()->Zoom(1.3);
    const auto footprint = peeltest::Grab(window);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    mapper->PeelEnabledOff();
    const auto hidden = peeltest::MeasureVisibility(footprint, peeltest::Grab(window));
    mapper->PeelEnabledOn();
    for (int mode :
      { vtkPeelFeaturePlacement::Extremes, vtkPeelFeaturePlacement::DistanceTransform })
    {
      placement->SetCenterMode(mode);
      Check(placement->Update(), "the placement succeeds");
      times.push_back(placement->GetLastPlacementTime());
      const auto shown = peeltest::MeasureVisibility(footprint, peeltest::Grab(window));
      const double* s = peel->GetHalfExtents();
      const double box = 8.0 * s[0] * s[1] * s[2];
      std::printf("view (%g, %g), %s centre: %lld footprint pixels, visible %.2f%% (without "
                  "the peel %.2f%%); box %.2f x the feature's bounding box; %lld of %lld rays "
                  "hit, %.2f ms\n",
        view[0], view[1], placement->GetCenterModeAsString(),
        static_cast<long long>(shown.Footprint), 100.0 * shown.Fraction(),
        100.0 * hidden.Fraction(), box / featureBox,
        static_cast<long long>(placement->GetNumberOfFeatureHits()),
        static_cast<long long>(placement->GetNumberOfRays()),
        1e3 * placement->GetLastPlacementTime());
      Check(shown.Footprint > 500, "the feature has a footprint");
      Check(shown.Fraction() >= 0.99, "at least 99% of the feature is revealed");
      Check(hidden.Fraction() < 0.2, "without the peel the feature is hidden");
    }
  }
  std::sort(times.begin(), times.end());
  std::printf("placement time: median %.2f ms\n", 1e3 * times[times.size() / 2]);
  Check(errors->GetErrorMessage().empty() && errors->GetWarningMessage().empty(),
    "no errors or warnings");

  // AutoUpdate: the peel follows the camera at the next render.
  placement->SetCenterModeToExtremes();
  placement->AutoUpdateOn();
  peeltest::LookAt(renderer, phantom, 40.0, 20.0);
  window->Render();
  const double* p0 = peel->GetSurfacePoint();
  const double first[3] = { p0[0], p0[1], p0[2] };
  peeltest::LookAt(renderer, phantom, 100.0, -20.0);
  window->Render();
  const double* p1 = peel->GetSurfacePoint();
  Check(std::abs(p1[0] - first[0]) + std::abs(p1[1] - first[1]) + std::abs(p1[2] - first[2]) > 1.0,
    "AutoUpdate: the peel moves with the camera");
  const vtkIdType hits = placement->GetNumberOfFeatureHits();
  window->Render();
  Check(placement->GetNumberOfFeatureHits() == hits, "AutoUpdate: an unchanged view casts no rays");
  placement->AutoUpdateOff();

  // Bad input: errors, the peel left as it was.
  double kept[6];
  std::copy(peel->GetSurfacePoint(), peel->GetSurfacePoint() + 3, kept);
  std::copy(peel->GetHalfExtents(), peel->GetHalfExtents() + 3, kept + 3);
  errors->Clear();
  placement->SetFeatureLabel(42);
  Check(!placement->Update() &&
      errors->GetErrorMessage().find("no voxel of label 42") != std::string::npos,
    "a label with no voxel: an error that says so");
  placement->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  placement->SetFeatureMask(nullptr);
  errors->Clear();
  Check(!placement->Update() &&
      errors->GetErrorMessage().find("no feature mask is set") != std::string::npos,
    "no label image: an error");
  // The deprecated names are aliases of the feature's.
  placement->SetLabelImage(labels);
  placement->SetLabel(7);
  Check(placement->GetFeatureMask() == labels && placement->GetFeatureLabel() == 7 &&
      placement->GetLabelImage() == labels && placement->GetLabel() == 7,
    "SetLabelImage and SetLabel set the feature mask and label");
  placement->SetLabel(vtkPeelPhantomSource::Feature);
  // A camera looking away from the feature.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(1000.0, 1000.0, 1000.0);
  camera->SetPosition(900.0, 900.0, 900.0);
  errors->Clear();
  Check(!placement->Update() && errors->GetWarningMessage().find("label 6") != std::string::npos,
    "a feature out of view: a warning");
  Check(std::equal(kept, kept + 3, peel->GetSurfacePoint()) &&
      std::equal(kept + 3, kept + 6, peel->GetHalfExtents()),
    "a failed placement leaves the peel as it was");
  // Said once: with AutoUpdate on, every frame of a camera that moves about
  // looking away asks again; the warning comes once until the problem
  // changes or a placement succeeds.
  errors->Clear();
  placement->AutoUpdateOn();
  int warnings = 0;
  for (int frame = 0; frame < 10; ++frame)
  {
    camera->Azimuth(3.0);
    window->Render();
    warnings += errors->GetWarning() ? 1 : 0;
    errors->Clear();
  }
  Check(
    warnings == 0, "a feature out of view while the camera moves: not said again on every frame");
  placement->SetFeatureLabel(42);
  camera->Azimuth(3.0);
  window->Render();
  Check(errors->GetError(), "another problem is said");
  errors->Clear();
  camera->Azimuth(3.0);
  window->Render();
  Check(!errors->GetError(), "and said once");
  placement->AutoUpdateOff();
  return peeltest::Result();
}
