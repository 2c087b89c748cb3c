// The GPU image-space peel against the CPU object-space peel: the phantom
// peeled by vtkPeelVolumeMapper must look like vtkPeelDeformFilter's output
// rendered by the stock ray caster, with the same peel matrix and transfer
// functions. The two differ by design at the cut surfaces: the GPU decides
// the region per sample, so a cut is sharp, while the CPU output holds the
// cut on its grid and the ray caster interpolates across it (a one-voxel ramp
// from tissue to empty whose intermediate values take other tissues' colours).
// The CPU output is therefore computed on a twice finer grid (Subdivision 2).
// The bounds on the RMSE and the block RMSE (of 8x8 means) are the largest
// values measured on llvmpipe plus 20% (docs/ACCURACY.md, "Image-test
// bounds"); a negative control (the CPU peel 30 degrees off) must exceed
// them.
#include "PeelTestScene.h"

#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelVolumeMapper.h"

int TestPeelVolumeMapperDeformReference(int, char*[])
{
  peeltest::Scene scene(peeltest::MakePhantom(80), 256, 256);
  vtkPeelPhantomSource* phantom = scene.Phantom;
  vtkPeel* peel = scene.Peel;
  const double direction[3] = { 0.2, -0.6, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, direction, 0.5);
  vtkVolume* volume = scene.Volume;
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(renderer, phantom, 15.0, 30.0);

  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputConnection(phantom->GetOutputPort(0));
  deform->SetPeel(peel);
  deform->SetScalarOpacity(volume->GetProperty()->GetScalarOpacity());
  deform->SetSubdivision(2);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  peeltest::ConfigureMapper(stockMapper, deform);
  auto stockVolume = peeltest::MakeVolume(stockMapper);

  int failures = 0;
  const double RMSEBound = 10.7;
  const double BlockRMSEBound = 5.4;
  for (double angle : { 60.0, 110.0, 160.0 })
  {
    peel->SetAngle(angle);
    renderer->RemoveAllViewProps();
    renderer->AddVolume(volume);
    auto gpu = peeltest::Grab(window); // also sets the peel's matrix for this view
    renderer->RemoveAllViewProps();
    renderer->AddVolume(stockVolume);
    auto cpu = peeltest::Grab(window);
    const auto d = peeltest::Compare(gpu, cpu);
    std::cout << "angle " << angle << ": GPU vs CPU RMSE " << d.RMSE << ", max " << d.Max
              << ", block RMSE " << d.BlockRMSE << ", differing pixels " << 100.0 * d.DiffFraction
              << "%\n";
    if (!d.Valid || d.RMSE > RMSEBound || d.BlockRMSE > BlockRMSEBound)
    {
      std::cerr << "FAILED: the GPU peel differs from the CPU reference\n";
      ++failures;
    }
  }

  // Negative control: the GPU at 110 degrees against the CPU at 80.
  peel->SetAngle(110.0);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  auto gpu = peeltest::Grab(window);
  peel->SetAngle(80.0);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(stockVolume);
  auto wrong = peeltest::Grab(window);
  const auto control = peeltest::Compare(gpu, wrong);
  std::cout << "control (30 degrees off): RMSE " << control.RMSE << ", block RMSE "
            << control.BlockRMSE << "\n";
  if (!(control.BlockRMSE > BlockRMSEBound))
  {
    std::cerr << "FAILED: the comparison does not tell a wrong peel from a right one\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
