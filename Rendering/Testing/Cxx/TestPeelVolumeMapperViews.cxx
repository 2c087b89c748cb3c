// Explorative peels from three views (thesis Fig. 5.6): the same peel on the
// phantom's upper front, seen from three azimuths, bends away from each
// viewer. The peel is view-dependent, so each viewport gets its own
// orientation.
#include "PeelRegressionTest.h"
#include "PeelTestScene.h"

#include "vtkMatrix4x4.h"
#include "vtkPeelVolumeMapper.h"

int TestPeelVolumeMapperViews(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  vtkNew<vtkPeel> peel;
  const double direction[3] = { 0.0, -0.8, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, direction, 0.55);
  peel->SetAngle(110.0);

  vtkNew<vtkPeelVolumeMapper> mapper;
  peeltest::ConfigureMapper(mapper, phantom);
  mapper->SetPeel(peel);
  auto volume = peeltest::MakeVolume(mapper);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(600, 220);
  const double azimuths[3] = { -60.0, 0.0, 60.0 };
  int failures = 0;
  for (int v = 0; v < 3; ++v)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(v / 3.0, 0.0, (v + 1) / 3.0, 1.0);
    renderer->SetBackground(0.1, 0.1, 0.15);
    renderer->AddVolume(volume);
    window->AddRenderer(renderer);
    peeltest::LookAt(renderer, phantom, azimuths[v], 30.0);
    window->Render();
    // The flap folds toward -x: x must point toward the viewer, i.e. the
    // template's x axis has a positive component along the direction from
    // the surface point to the eye.
    vtkMatrix4x4* m = peel->GetTemplateMatrix();
    const double* eye = renderer->GetActiveCamera()->GetPosition();
    const double* p = peel->GetSurfacePoint();
    double dot = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      dot += m->GetElement(i, 0) * (eye[i] - p[i]);
    }
    if (!(dot > 0.0))
    {
      std::cerr << "view " << v << ": the peel does not open toward the viewer\n";
      ++failures;
    }
  }
  window->Render();
  const bool passed = peeltest::RegressionTest(window, argc, argv);
  return (failures == 0 && passed) ? EXIT_SUCCESS : EXIT_FAILURE;
}
