// Gradient opacity from the gradient of the peeled field: with a function
// that keeps only boundaries (3D Slicer's presets carry one), the peel's
// cut faces are boundaries between tissue and the emptied region, so they
// stay opaque as the phantom's own surfaces do, while homogeneous tissue
// fades. The peeled image with gradient opacity must differ from the one
// without it, and match the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkPiecewiseFunction.h"

int TestPeelVolumeMapperGradientOpacity(int argc, char* argv[])
{
  peeltest::Scene scene(peeltest::MakePhantom(96), 300, 300);
  const double direction[3] = { 0.0, -0.5, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
  scene.Peel->SetAngle(120.0);
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(scene.Renderer, scene.Phantom, 20.0, 25.0);
  auto plain = peeltest::Grab(window);

  // Transparent below a quarter of the largest gradient's normalised range,
  // opaque from a half of it (the ray caster maps gradient magnitudes over
  // a quarter of the scalar range).
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(0.0, 0.0);
  gradient->AddPoint(8.0, 0.0);
  gradient->AddPoint(32.0, 1.0);
  gradient->AddPoint(255.0, 1.0);
  scene.Volume->GetProperty()->SetGradientOpacity(gradient);
  auto withGradient = peeltest::Grab(window);
  const auto d = peeltest::Compare(plain, withGradient);
  std::cout << "with gradient opacity: " << 100.0 * d.DiffFraction
            << "% of the pixels change, RMSE " << d.RMSE << "\n";
  peeltest::Check(d.Valid && d.DiffFraction > 0.1, "gradient opacity changes the peeled image");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
