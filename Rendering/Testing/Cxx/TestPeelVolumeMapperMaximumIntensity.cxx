// Maximum intensity projection through the peel: the phantom's upper half
// seen from above, where the bone shell is the brightest material on every
// ray that meets it. The peel's opening removes the shell there, so the
// projection shows what lies below it (the feature, the interior), and the
// flap carries its shell material aside; empty space is never the maximum.
// The opening's pixels must be darker than the shell's without the peel,
// and the image must match the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkExtractVOI.h"

int TestPeelVolumeMapperMaximumIntensity(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  vtkNew<vtkExtractVOI> upper;
  upper->SetInputConnection(phantom->GetOutputPort(0));
  upper->SetVOI(0, 95, 0, 95, 48, 95);
  peeltest::Scene scene(phantom, 300, 300);
  peeltest::ConfigureMapper(scene.Mapper, upper);
  scene.Mapper->SetBlendModeToMaximumIntensity();
  const double direction[3] = { 0.0, -0.5, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, phantom, direction, 0.6);
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(scene.Renderer, phantom, 20.0, 60.0);
  scene.Peel->SetAngle(0.0);
  auto closed = peeltest::Grab(window);
  scene.Peel->SetAngle(120.0);
  auto open = peeltest::Grab(window);

  // Where the peel changed the projection, it is darker: the shell (the
  // maximum) is gone from the opening.
  const peeltest::Changes changes = peeltest::CountChanges(closed, open);
  const vtkIdType changed = changes.Changed, darker = changes.Darker;
  std::cout << "pixels the peel changes " << changed << ", darker " << darker << "\n";
  peeltest::Check(changed > 2000 && darker > 0.9 * changed,
    "the opening shows what lies below the shell, darker than the shell");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
