// A curling peel (vtkPeel::SetTemplateTypeToCurl; docs/DESIGN.md §3.2.2): the flap
// bends progressively from the hinge instead of turning as a rigid plate.
//  - the baseline: the phantom with a curling peel at 100 degrees, its
//    matrix held and seen along the hinge (the bent flap in profile);
//  - the GPU image against vtkPeelDeformFilter with the same peel, rendered
//    by the stock mapper (bounds: the largest measured values plus 20%, as
//    in TestPeelVolumeMapperDeformReference); negative control: the CPU with
//    the rigid peel of the same angle and matrix;
//  - switching between rigid and curl rebuilds the shader once, animating
//    the curl's angle never;
//  - the analytic mode renders a curling peel in Template mode, with one
//    warning, and the same image.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCallbackCommand.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkTestErrorObserver.h"

int TestPeelVolumeMapperCurl(int argc, char* argv[])
{
  using peeltest::Check;
  peeltest::Scene scene(peeltest::MakePhantom(80), 256, 256);
  vtkPeelPhantomSource* phantom = scene.Phantom;
  vtkPeel* peel = scene.Peel;
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  const double direction[3] = { 0.2, -0.6, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, direction, 0.5);
  peel->SetAngle(120.0);
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(renderer, phantom, 15.0, 30.0);
  auto rigid = peeltest::Grab(window);
  const vtkIdType builds = mapper->GetNumberOfShaderBuilds();
  peel->SetTemplateTypeToCurl();
  auto curled = peeltest::Grab(window);
  Check(mapper->GetNumberOfShaderBuilds() == builds + 1, "curling rebuilds the shader once");
  for (double angle : { 100.0, 140.0, 120.0 })
  {
    peel->SetAngle(angle);
    window->Render();
  }
  Check(mapper->GetNumberOfShaderBuilds() == builds + 1, "animating the curl never rebuilds");
  const auto change = peeltest::Compare(rigid, curled);
  std::cout << "curl vs rigid (GPU): RMSE " << change.RMSE << ", block RMSE " << change.BlockRMSE
            << "\n";

  // The CPU reference.
  peeltest::CpuReference reference(scene);
  reference.Deform->SetPeel(peel);
  vtkVolume* stockVolume = reference.Volume;
  auto render = [&](vtkVolume* v) { return peeltest::GrabAlone(renderer, window, v); };
  // The largest values measured at 60, 120, 170 degrees plus 20%; the CPU
  // rigid peel against the GPU curl exceeds them (docs/SEVERAL_PEELS.md).
  const double RMSEBound = 10.2;
  const double BlockRMSEBound = 5.3;
  int failures = 0;
  for (double angle : { 60.0, 120.0, 170.0 })
  {
    peel->SetAngle(angle);
    auto gpu = render(scene.Volume);
    auto cpu = render(stockVolume);
    const auto d = peeltest::Compare(gpu, cpu);
    std::cout << "curl at " << angle << ": GPU vs CPU RMSE " << d.RMSE << ", max " << d.Max
              << ", block RMSE " << d.BlockRMSE << "\n";
    Check(d.Valid && d.RMSE <= RMSEBound && d.BlockRMSE <= BlockRMSEBound,
      "the curl on the GPU matches the CPU reference");
  }
  // Negative control: the rigid peel on the CPU against the curl.
  peel->SetAngle(120.0);
  auto gpu = render(scene.Volume);
  peel->SetTemplateTypeToRigid();
  auto cpuRigid = render(stockVolume);
  const auto control = peeltest::Compare(gpu, cpuRigid);
  std::cout << "control (CPU rigid): RMSE " << control.RMSE << ", block RMSE " << control.BlockRMSE
            << "\n";
  Check(control.BlockRMSE > BlockRMSEBound, "the comparison tells the curl from the rigid peel");
  peel->SetTemplateTypeToCurl();

  // The analytic mode: Template mode for a curl, one warning.
  vtkNew<vtkTest::ErrorObserver> warnings;
  mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  int count = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&count);
  counter->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  mapper->AddObserver(vtkCommand::WarningEvent, counter);
  auto templated = render(scene.Volume);
  mapper->SetSamplingModeToAnalytic();
  auto analytic = render(scene.Volume);
  window->Render();
  Check(count == 1 && warnings->CheckWarningMessage("rendering in Template mode") == 0,
    "analytic and curling: one warning");
  Check(
    peeltest::Compare(templated, analytic).Max == 0, "analytic and curling: the template's image");
  mapper->SetSamplingModeToTemplate();

  // The baseline: the curl at 100 degrees, held fixed and seen along the
  // hinge, so that the bent flap shows in profile.
  peel->SetAngle(100.0);
  window->Render();
  vtkNew<vtkMatrix4x4> held;
  held->DeepCopy(peel->GetTemplateMatrix());
  peel->SetTemplateMatrix(held);
  peel->SetOrientationModeToFixed();
  // Along the hinge (the template's y axis), up the normal.
  double y[3] = { held->GetElement(0, 1), held->GetElement(1, 1), held->GetElement(2, 1) };
  const double length = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  const double* p0 = peel->GetSurfacePoint();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(p0[0], p0[1], p0[2]);
  camera->SetPosition(
    p0[0] + 200.0 * y[0] / length, p0[1] + 200.0 * y[1] / length, p0[2] + 200.0 * y[2] / length);
  camera->SetViewUp(peel->GetNormal());
  renderer->ResetCamera();
  camera->SetFocalPoint(p0[0], p0[1], p0[2]);
  camera->Zoom(4.0);
  renderer->ResetCameraClippingRange();
  window->Render();
  const bool passed = peeltest::RegressionTest(window, argc, argv);
  return (peeltest::Result() == EXIT_SUCCESS && passed && failures == 0) ? EXIT_SUCCESS
                                                                         : EXIT_FAILURE;
}
