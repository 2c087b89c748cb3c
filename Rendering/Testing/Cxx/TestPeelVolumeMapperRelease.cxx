// Graphics resources: ReleaseGraphicsResources frees the peel's
// textures with the ray caster's, and the next frame builds everything
// again and draws the same image, the flap standing outside the volume's
// box included; so does a window that is closed and opened again, and a
// mapper moved to another window.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

namespace
{
using peeltest::Check;

void CheckSame(vtkImageData* expected, vtkImageData* image, const std::string& what)
{
  const auto d = peeltest::Compare(expected, image);
  std::cout << what << ": max " << d.Max << ", differing pixels " << 100.0 * d.DiffFraction
            << "%\n";
  Check(d.Valid && d.Max == 0, what + ": the same image");
}
}

int TestPeelVolumeMapperRelease(int, char*[])
{
  // The phantom fills its box at the top and the lifted flap stands above
  // it (as in TestPeelVolumeMapperOutside): a lost ray box would show.
  auto phantom = vtkSmartPointer<vtkPeelPhantomSource>::New();
  phantom->SetDimensions(48, 48, 48);
  phantom->SetRelativeRadii(0.8, 0.8, 0.97);
  phantom->Update();
  peeltest::Scene scene(phantom, 128, 128);
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.3);
  scene.Peel->SetAngle(100.0);
  peeltest::LookAt(scene.Renderer, phantom, 0.0, 15.0);
  scene.Renderer->GetActiveCamera()->Zoom(0.8);
  auto expected = peeltest::Grab(scene.Window);
  const vtkIdType uploads = scene.Mapper->GetNumberOfTemplateUploads();
  const vtkIdType builds = scene.Mapper->GetNumberOfShaderBuilds();

  scene.Mapper->ReleaseGraphicsResources(scene.Window);
  CheckSame(expected, peeltest::Grab(scene.Window), "after ReleaseGraphicsResources");
  Check(scene.Mapper->GetNumberOfTemplateUploads() == uploads + 1,
    "after ReleaseGraphicsResources: the template is uploaded again");
  Check(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1,
    "after ReleaseGraphicsResources: the shader is built again");

  // A closed window releases everything; opened again it draws the same.
  scene.Window->Finalize();
  CheckSame(expected, peeltest::Grab(scene.Window), "window closed and opened again");

  // The same volume in another window.
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 128, 128);
  renderer->SetActiveCamera(scene.Renderer->GetActiveCamera());
  scene.Renderer->RemoveVolume(scene.Volume);
  scene.Window->Finalize();
  renderer->AddVolume(scene.Volume);
  CheckSame(expected, peeltest::Grab(window), "another window");
  return peeltest::Result();
}
