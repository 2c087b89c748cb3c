// Material shown through the template uses its own colour (thesis Fig. 5.2):
// the flap is drawn in blue tones while the rest keeps the phantom preset.
// The flap's pixels must be bluer than the same pixels without the separate
// function.
#include "PeelRegressionTest.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPiecewiseFunction.h"

int TestPeelVolumeMapperPeeledTransferFunction(int argc, char* argv[])
{
  peeltest::Scene scene(peeltest::MakePhantom(96), 300, 300);
  const double direction[3] = { 0.0, -0.5, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
  scene.Peel->SetAngle(120.0);
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(scene.Renderer, scene.Phantom, 20.0, 25.0);
  auto plain = peeltest::Grab(window);

  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantomPeeled(color, opacity);
  mapper->SetPeeledColor(color);
  mapper->SetPeeledScalarOpacity(opacity);
  auto tinted = peeltest::Grab(window);

  // Pixels that changed must have become bluer (the flap), and there must be
  // enough of them.
  auto* a = vtkUnsignedCharArray::SafeDownCast(plain->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(tinted->GetPointData()->GetScalars());
  vtkIdType changed = 0, bluer = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const int dr = b->GetValue(3 * i) - a->GetValue(3 * i);
    const int db = b->GetValue(3 * i + 2) - a->GetValue(3 * i + 2);
    if (std::abs(dr) + std::abs(db) > 8)
    {
      ++changed;
      bluer += db > dr;
    }
  }
  std::cout << "changed pixels " << changed << ", bluer " << bluer << "\n";
  int failures = 0;
  if (changed < 500 || bluer < 0.95 * changed)
  {
    std::cerr << "FAILED: the flap does not use the separate transfer function\n";
    ++failures;
  }
  const bool passed = peeltest::RegressionTest(window, argc, argv);
  return (failures == 0 && passed) ? EXIT_SUCCESS : EXIT_FAILURE;
}
