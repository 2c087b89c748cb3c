// A clipping plane together with a peel: the plane still clips (half of the
// phantom, flap included, is cut away) and the peel still opens the rest.
#include "PeelRegressionTest.h"
#include "PeelTestScene.h"

#include "vtkPeelVolumeMapper.h"
#include "vtkPlane.h"

int TestPeelVolumeMapperClipping(int argc, char* argv[])
{
  peeltest::Scene scene(peeltest::MakePhantom(96), 300, 300);
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, up, 0.5);
  scene.Peel->SetAngle(100.0);
  double c[3], a[3];
  scene.Phantom->GetOuterEllipsoid(c, a);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(c[0] + 0.25 * a[0], c[1], c[2]);
  plane->SetNormal(-1.0, 0.0, 0.0); // keeps x < origin
  scene.Mapper->AddClippingPlane(plane);
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(scene.Renderer, scene.Phantom, 35.0, 35.0);
  window->Render();
  return peeltest::RegressionTest(window, argc, argv) ? EXIT_SUCCESS : EXIT_FAILURE;
}
