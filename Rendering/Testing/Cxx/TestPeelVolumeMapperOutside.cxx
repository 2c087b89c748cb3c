// A peel whose flap rotates outside the volume's bounds: the flap is still
// drawn (the rays run through the template box too). The phantom fills its
// box tightly at the top, and a flap longer (x half extent) than the cut is
// deep stands above the surface when lifted to 100 degrees: above the
// volume's box. Pixels where the stock mapper shows only background must show
// the flap.
#include "PeelRegressionTest.h"
#include "PeelTestScene.h"

#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelVolumeMapper.h"

int TestPeelVolumeMapperOutside(int argc, char* argv[])
{
  auto phantom = vtkSmartPointer<vtkPeelPhantomSource>::New();
  phantom->SetDimensions(96, 96, 96);
  phantom->SetRelativeRadii(0.8, 0.8, 0.97);
  phantom->Update();
  peeltest::Scene scene(phantom, 300, 300);
  const double direction[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, phantom, direction, 0.3);
  scene.Peel->SetAngle(100.0);
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  vtkVolume* volume = scene.Volume;
  peeltest::LookAt(renderer, phantom, 0.0, 15.0);
  renderer->GetActiveCamera()->Zoom(0.8);
  auto peeled = peeltest::Grab(window);

  // The same view with the stock mapper.
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  peeltest::ConfigureMapper(stockMapper, phantom);
  auto stockVolume = peeltest::MakeVolume(stockMapper);
  renderer->RemoveVolume(volume);
  renderer->AddVolume(stockVolume);
  auto stock = peeltest::Grab(window);
  renderer->RemoveVolume(stockVolume);
  renderer->AddVolume(volume);

  // Pixels covered by the peeled render but background in the stock one:
  // the flap outside the volume.
  const unsigned char background[3] = { 26, 26, 38 };
  vtkIdType outside = 0;
  auto* a = vtkUnsignedCharArray::SafeDownCast(peeled->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(stock->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const bool stockBackground = std::abs(b->GetValue(3 * i) - background[0]) <= 1 &&
      std::abs(b->GetValue(3 * i + 1) - background[1]) <= 1 &&
      std::abs(b->GetValue(3 * i + 2) - background[2]) <= 1;
    const bool peelBackground = std::abs(a->GetValue(3 * i) - background[0]) <= 1 &&
      std::abs(a->GetValue(3 * i + 1) - background[1]) <= 1 &&
      std::abs(a->GetValue(3 * i + 2) - background[2]) <= 1;
    outside += stockBackground && !peelBackground;
  }
  std::cout << "flap pixels outside the stock silhouette: " << outside << "\n";
  int failures = 0;
  if (outside < 300)
  {
    std::cerr << "FAILED: the flap outside the volume is not drawn\n";
    ++failures;
  }
  window->Render();
  const bool passed = peeltest::RegressionTest(window, argc, argv);
  return (failures == 0 && passed) ? EXIT_SUCCESS : EXIT_FAILURE;
}
