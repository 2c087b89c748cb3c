// A clipping plane together with a peel: the plane still clips (half of the
// phantom, flap included, is cut away) and the peel still opens the rest.
#include "PeelTestScene.h"

#include "vtkPeelVolumeMapper.h"
#include "vtkPlane.h"
#include "vtkRegressionTestImage.h"

int TestPeelVolumeMapperClipping(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.5);
  peel->SetAngle(100.0);

  vtkNew<vtkPeelVolumeMapper> mapper;
  mapper->SetInputConnection(phantom->GetOutputPort(0));
  mapper->SetPeel(peel);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);
  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(c[0] + 0.25 * a[0], c[1], c[2]);
  plane->SetNormal(-1.0, 0.0, 0.0); // keeps x < origin
  mapper->AddClippingPlane(plane);
  auto volume = peeltest::MakeVolume(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  peeltest::LookAt(renderer, phantom, 35.0, 35.0);
  window->Render();
  return vtkRegressionTestImageThreshold(window, 0.05) != vtkTesting::FAILED ? EXIT_SUCCESS
                                                                             : EXIT_FAILURE;
}
