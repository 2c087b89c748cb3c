// Cross-check against the stock ray caster in the same process:
//  - no peel, and a peel with PeelEnabled off: the same shader source and the
//    same image, pixel for pixel;
//  - a peel at angle 0: the same image up to rounding;
//  - a peel switched on and off again: back to the stock shader exactly.
#include "PeelShaderRecorder.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"

#include <string>

namespace
{
using peeltest::Check;
using peeltest::ShaderRecorder;

struct Pipeline
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkVolume> Volume;
  ShaderRecorder Recorder;

  Pipeline(vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkPeelPhantomSource* phantom)
  {
    peeltest::ConfigureMapper(mapper, phantom);
    mapper->AddObserver(vtkCommand::UpdateShaderEvent, this->Recorder.Command);
    this->Volume = peeltest::MakeVolume(mapper);
    this->Renderer->AddVolume(this->Volume);
    peeltest::ConfigureWindow(this->Window, this->Renderer, 256, 256);
    peeltest::LookAt(this->Renderer, phantom, 30.0, 35.0);
  }

  // Two renders: the first may build the shader, the second records it.
  vtkSmartPointer<vtkImageData> Render()
  {
    this->Window->Render();
    return peeltest::Grab(this->Window);
  }
};
}

int TestPeelVolumeMapperStock(int, char*[])
{
  auto phantom = peeltest::MakePhantom(64);

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  Pipeline stock(stockMapper, phantom);
  vtkNew<vtkPeelVolumeMapper> peelMapper;
  Pipeline peeled(peelMapper, phantom);

  auto stockImage = stock.Render();
  auto image = peeled.Render();
  auto d = peeltest::Compare(stockImage, image);
  Check(d.Valid && d.Max == 0, "no peel: the image equals the stock mapper's");
  Check(!stock.Recorder.Source.empty() && stock.Recorder.Source == peeled.Recorder.Source,
    "no peel: the shader is the stock one, byte for byte");
  std::cout << "no peel: max difference " << d.Max << "\n";

  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.5);
  peelMapper->SetPeel(peel);
  peelMapper->PeelEnabledOff();
  image = peeled.Render();
  d = peeltest::Compare(stockImage, image);
  Check(d.Valid && d.Max == 0, "peel disabled: the image equals the stock mapper's");
  Check(stock.Recorder.Source == peeled.Recorder.Source, "peel disabled: the stock shader");

  // Angle 0: the template displaces nothing; only rounding may differ.
  peelMapper->PeelEnabledOn();
  peel->SetAngle(0.0);
  image = peeled.Render();
  d = peeltest::Compare(stockImage, image);
  std::cout << "angle 0: RMSE " << d.RMSE << ", max " << d.Max << ", differing pixels "
            << 100.0 * d.DiffFraction << "%\n";
  Check(stock.Recorder.Source != peeled.Recorder.Source, "peel on: a peel shader");
  // Rounding only (docs/ACCURACY.md, "Image-test bounds").
  Check(d.Valid && d.Max <= 1 && d.DiffFraction < 0.001, "angle 0: the stock image up to rounding");

  // The camera inside the volume and the template box (the near plane cuts
  // both): still the stock image at angle 0.
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(stock.Renderer->GetActiveCamera());
  for (Pipeline* p : { &stock, &peeled })
  {
    vtkCamera* camera = p->Renderer->GetActiveCamera();
    camera->SetPosition(peel->GetSurfacePoint());
    camera->SetFocalPoint(phantom->GetDensityOutput()->GetCenter());
    camera->SetViewAngle(60.0);
    p->Renderer->ResetCameraClippingRange();
  }
  auto stockInside = stock.Render();
  auto inside = peeled.Render();
  d = peeltest::Compare(stockInside, inside);
  std::cout << "camera inside, angle 0: RMSE " << d.RMSE << ", max " << d.Max
            << ", differing pixels " << 100.0 * d.DiffFraction << "%\n";
  Check(d.Valid && d.Max <= 1 && d.DiffFraction < 0.001,
    "camera inside the box, angle 0: the stock image up to rounding");
  peel->SetAngle(120.0);
  inside = peeled.Render();
  const unsigned char background[3] = { 26, 26, 38 };
  Check(peeltest::CountForeground(inside, background) > 1000,
    "camera inside the box, open peel: the inside is drawn");
  for (Pipeline* p : { &stock, &peeled })
  {
    p->Renderer->GetActiveCamera()->DeepCopy(saved);
  }

  // An open peel changes the image; switching it off restores the stock
  // shader and image exactly.
  peel->SetAngle(90.0);
  image = peeled.Render();
  d = peeltest::Compare(stockImage, image);
  Check(d.Valid && d.DiffFraction > 0.05, "an open peel changes the image");
  peelMapper->SetPeel(nullptr);
  image = peeled.Render();
  d = peeltest::Compare(stockImage, image);
  Check(d.Valid && d.Max == 0, "peel removed: the image equals the stock mapper's again");
  Check(stock.Recorder.Source == peeled.Recorder.Source, "peel removed: the stock shader again");
  Check(peeled.Volume->GetShaderProperty()->GetFragmentCustomUniforms()->GetNumberOfUniforms() == 0,
    "peel removed: no custom uniforms left behind");

  return peeltest::Result();
}
