// The analytic sampling mode (the rigid peel's exact inverse in the shader,
// no texture) against the template mode: at angle 0 both are the same image
// up to rounding; open, the analytic peel differs from the 64^3 template
// only where the template's nearest-point regions step (the cut surfaces),
// and with smooth regions not at all, at any template resolution; switching
// modes rebuilds the shader once, animating it never.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include <string>

using peeltest::Check;

int TestPeelVolumeMapperAnalytic(int, char*[])
{
  peeltest::Scene scene(peeltest::MakePhantom(64), 256, 256);
  const double direction[3] = { 0.2, -0.6, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
  peeltest::LookAt(scene.Renderer, scene.Phantom, 15.0, 30.0);

  // At angle 0 the analytic and the template peels displace nothing: the
  // same image up to rounding (the stock comparison is TestPeelVolumeMapperStock).
  scene.Peel->SetAngle(0.0);
  auto closedTemplate = peeltest::Grab(scene.Window);
  scene.Mapper->SetSamplingModeToAnalytic();
  auto closed = peeltest::Grab(scene.Window);
  auto d = peeltest::Compare(closedTemplate, closed);
  std::cout << "analytic vs template at angle 0: max " << d.Max << ", differing pixels "
            << 100.0 * d.DiffFraction << "%\n";
  Check(d.Valid && d.Max <= 1 && d.DiffFraction < 0.001, "analytic angle 0: the template image");
  const vtkIdType uploads = scene.Mapper->GetNumberOfTemplateUploads();

  const vtkIdType builds = scene.Mapper->GetNumberOfShaderBuilds();
  for (double angle : { 30.0, 60.0, 90.0, 110.0 })
  {
    scene.Peel->SetAngle(angle);
    scene.Window->Render();
  }
  Check(scene.Mapper->GetNumberOfShaderBuilds() == builds, "animating analytic: no rebuild");
  Check(scene.Mapper->GetNumberOfTemplateUploads() == uploads, "analytic mode uploads no template");
  auto analytic = peeltest::Grab(scene.Window);

  scene.Mapper->SetSamplingModeToTemplate();
  scene.Mapper->SmoothRegionsOff(); // the thesis's binary mask
  auto templated = peeltest::Grab(scene.Window);
  Check(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1, "a mode switch rebuilds once");
  d = peeltest::Compare(analytic, templated);
  std::cout << "binary template 64^3 vs analytic at 110 degrees: RMSE " << d.RMSE << ", max "
            << d.Max << ", block RMSE " << d.BlockRMSE << "\n";
  // The differences sit on the cut surfaces, where the template's regions
  // step at its texels; the bounds are the measured values plus 25%
  // (docs/ACCURACY.md, "Image-test bounds"). An open peel is far from a
  // closed one (RMSE > 10).
  Check(
    d.Valid && d.RMSE < 3.55 && d.BlockRMSE < 0.74, "the template agrees with the analytic peel");

  // Smooth regions (tests on the interpolated source position): for the
  // rigid peel, whose displacement is linear and written at every grid
  // point, interpolation is exact, so the template gives the analytic
  // image up to rounding at any resolution, cut surfaces included (the
  // gradient's full-rule band does not depend on the resolution either).
  scene.Mapper->SmoothRegionsOn();
  auto smooth = peeltest::Grab(scene.Window);
  Check(scene.Mapper->GetNumberOfShaderBuilds() == builds + 2, "smooth regions rebuild once");
  for (int resolution : { 64, 16, 33, 128 })
  {
    scene.Peel->SetTemplateResolution(resolution, resolution, resolution);
    smooth = peeltest::Grab(scene.Window);
    const auto s = peeltest::Compare(analytic, smooth);
    std::cout << "smooth template " << resolution << "^3 vs analytic at 110 degrees: RMSE "
              << s.RMSE << ", max " << s.Max << ", differing pixels " << 100.0 * s.DiffFraction
              << "%\n";
    // Rounding only (docs/ACCURACY.md, "Image-test bounds").
    Check(s.Valid && s.Max <= 2 && s.DiffFraction < 0.001,
      "smooth regions: the analytic image at template resolution " + std::to_string(resolution));
  }
  Check(scene.Mapper->GetNumberOfShaderBuilds() == builds + 2, "resolution changes: no rebuild");

  const auto open = peeltest::Compare(closed, analytic);
  Check(open.RMSE > 10.0, "the open peel differs from the closed one");
  return peeltest::Result();
}
