// Animating a peel never rebuilds the shader: 24 frames that change the
// angle, depth, half extents, surface point, the camera and (in Fixed mode)
// the template matrix build the shader once. Each angle change uploads one
// template and nothing else does. A scene whose features change (a separate
// peel transfer function) rebuilds exactly once more.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPiecewiseFunction.h"

#include <string>

namespace
{
using peeltest::Check;
}

int TestPeelVolumeMapperAnimation(int, char*[])
{
  peeltest::Scene scene(peeltest::MakePhantom(48), 128, 128);
  vtkPeel* peel = scene.Peel;
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, scene.Phantom, up, 0.5);
  peeltest::LookAt(renderer, scene.Phantom, 0.0, 30.0);

  window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == 1, "the first frame builds the shader");
  const vtkIdType uploadsBefore = mapper->GetNumberOfTemplateUploads();
  Check(uploadsBefore == 1, "the first frame uploads the template");

  const double* p0 = peel->GetSurfacePoint();
  const double start[3] = { p0[0], p0[1], p0[2] };
  const int frames = 24;
  for (int f = 1; f <= frames; ++f)
  {
    peel->SetAngle(180.0 * f / frames);
    peel->SetDepth(4.0 + 0.2 * f);
    peel->SetHalfExtents(10.0 + 0.1 * f, 9.0, 10.0 + 0.05 * f);
    peel->SetSurfacePoint(start[0] + 0.1 * f, start[1], start[2]);
    renderer->GetActiveCamera()->Azimuth(7.0);
    window->Render();
  }
  std::cout << "after " << frames << " animated frames: " << mapper->GetNumberOfShaderBuilds()
            << " shader build(s), " << mapper->GetNumberOfTemplateUploads()
            << " template uploads\n";
  Check(mapper->GetNumberOfShaderBuilds() == 1, "animating the peel never rebuilds the shader");
  Check(mapper->GetNumberOfTemplateUploads() == uploadsBefore + frames,
    "one template upload per angle change");

  // Frames where only the camera and placement move: no upload.
  for (int f = 0; f < 5; ++f)
  {
    renderer->GetActiveCamera()->Elevation(3.0);
    renderer->GetActiveCamera()->OrthogonalizeViewUp();
    peel->SetDepth(6.0 + f);
    window->Render();
  }
  Check(mapper->GetNumberOfTemplateUploads() == uploadsBefore + frames,
    "moving the camera or the cut uploads no template");

  // Fixed mode: animating the matrix is a uniform too.
  peel->SetOrientationModeToFixed();
  vtkNew<vtkMatrix4x4> m;
  for (int f = 0; f < 5; ++f)
  {
    m->Identity();
    m->SetElement(0, 0, 10.0 + f);
    m->SetElement(1, 1, 8.0);
    m->SetElement(2, 2, 9.0);
    m->SetElement(0, 3, start[0]);
    m->SetElement(1, 3, start[1]);
    m->SetElement(2, 3, start[2] - 5.0);
    peel->SetTemplateMatrix(m);
    window->Render();
  }
  Check(mapper->GetNumberOfShaderBuilds() == 1, "animating a fixed matrix never rebuilds");

  // A feature change (the separate transfer function) rebuilds once.
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantomPeeled(color, opacity);
  mapper->SetPeeledColor(color);
  window->Render();
  window->Render();
  color->AddRGBPoint(100.0, 1.0, 0.0, 0.0); // editing the function is a texture upload
  window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == 2, "a new feature rebuilds exactly once");
  return peeltest::Result();
}
