// The peel mapper lights the volume exactly as the stock ray caster does,
// and turning the camera never rebuilds its shader, under every kind of
// light: the default headlight, a dimmed headlight (the ray caster's
// general lighting), a headlight with a positional scene light, a camera
// light, and lights that do not follow the camera. VTK 9.2 and later
// rebuild the stock shader whenever a light moves (the headlight moves with
// the camera); the peel mapper's steady copies of the lights must keep the
// lighting while saving those builds. Changing a light's colour, or adding
// one, rebuilds once (from VTK 9.2 on; VTK 9.1's ray caster keeps the
// lights its shader was built for, and so does the peel mapper there) and
// still lights as the stock mapper does.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkVersionMacros.h"
#include "vtkVolumeProperty.h"

#include <functional>
#include <string>

namespace
{
using peeltest::Check;

struct Pipeline
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkVolume> Volume;

  Pipeline(vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkPeelPhantomSource* phantom)
  {
    peeltest::ConfigureMapper(mapper, phantom);
    this->Volume = peeltest::MakeVolume(mapper);
    this->Volume->GetProperty()->ShadeOn();
    this->Volume->GetProperty()->SetSpecular(0.4);
    this->Renderer->AddVolume(this->Volume);
    peeltest::ConfigureWindow(this->Window, this->Renderer, 160, 160);
    peeltest::LookAt(this->Renderer, phantom, 20.0, 25.0);
  }
};

// One light setup, applied to a renderer (each renderer gets its own lights).
using Setup = std::function<void(vtkRenderer*)>;

vtkSmartPointer<vtkLight> Headlight(double intensity)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToHeadlight();
  light->SetIntensity(intensity);
  return light;
}
}

int TestPeelVolumeMapperLights(int, char*[])
{
  auto phantom = peeltest::MakePhantom(48);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  Pipeline stock(stockMapper, phantom);
  vtkNew<vtkPeelVolumeMapper> peelMapper;
  Pipeline peeled(peelMapper, phantom);

  const std::pair<std::string, Setup> setups[] = {
    { "the default headlight", [](vtkRenderer*) {} },
    { "a dimmed headlight", [](vtkRenderer* r) { r->AddLight(Headlight(0.6)); } },
    { "a headlight and a positional scene light",
      [](vtkRenderer* r)
      {
        r->AddLight(Headlight(0.7));
        vtkNew<vtkLight> spot;
        spot->SetLightTypeToSceneLight();
        spot->SetPositional(true);
        spot->SetPosition(-40.0, -60.0, 90.0);
        spot->SetFocalPoint(24.0, 24.0, 24.0);
        spot->SetConeAngle(40.0);
        spot->SetColor(1.0, 0.8, 0.6);
        spot->SetIntensity(0.6);
        r->AddLight(spot);
      } },
    { "a camera light",
      [](vtkRenderer* r)
      {
        vtkNew<vtkLight> light;
        light->SetLightTypeToCameraLight();
        light->SetPosition(0.5, 0.5, 1.0);
        light->SetFocalPoint(0.0, 0.0, 0.0);
        r->AddLight(light);
      } },
    { "a headlight that does not follow the camera",
      [](vtkRenderer* r)
      {
        r->AddLight(Headlight(0.8));
        r->LightFollowCameraOff();
      } },
  };

  for (const auto& setup : setups)
  {
    for (Pipeline* p : { &stock, &peeled })
    {
      p->Renderer->RemoveAllLights();
      p->Renderer->LightFollowCameraOn();
      setup.second(p->Renderer);
      peeltest::LookAt(p->Renderer, phantom, 20.0, 25.0);
      p->Window->Render();
    }
    const vtkIdType builds = peelMapper->GetNumberOfShaderBuilds();
    int maxDifference = 0;
    for (int frame = 0; frame < 6; ++frame)
    {
      for (Pipeline* p : { &stock, &peeled })
      {
        p->Renderer->GetActiveCamera()->Azimuth(11.0);
        p->Renderer->GetActiveCamera()->Elevation(4.0);
        p->Renderer->GetActiveCamera()->OrthogonalizeViewUp();
      }
      auto d = peeltest::Compare(peeltest::Grab(stock.Window), peeltest::Grab(peeled.Window));
      Check(d.Valid, setup.first + ": images to compare");
      maxDifference = std::max(maxDifference, d.Max);
    }
    std::cout << setup.first << ": max difference " << maxDifference << ", "
              << peelMapper->GetNumberOfShaderBuilds() - builds << " builds while turning\n";
    Check(maxDifference == 0, setup.first + ": lit exactly as the stock mapper lights it");
    Check(peelMapper->GetNumberOfShaderBuilds() == builds,
      setup.first + ": turning the camera builds no shader");
  }

  // A light's colour changes: the image follows, as the stock one does.
  for (Pipeline* p : { &stock, &peeled })
  {
    p->Renderer->RemoveAllLights();
    p->Renderer->LightFollowCameraOn();
    p->Renderer->AddLight(Headlight(0.7));
    p->Window->Render();
  }
  auto before = peeltest::Grab(peeled.Window);
  for (Pipeline* p : { &stock, &peeled })
  {
    vtkLight* light = vtkLight::SafeDownCast(p->Renderer->GetLights()->GetItemAsObject(0));
    light->SetDiffuseColor(1.0, 0.4, 0.4);
  }
  auto stockRed = peeltest::Grab(stock.Window);
  auto red = peeltest::Grab(peeled.Window);
  auto d = peeltest::Compare(stockRed, red);
  Check(d.Valid && d.Max == 0, "a recoloured light: lit as the stock mapper lights it");
  d = peeltest::Compare(before, red);
  Check(d.Valid && d.DiffFraction > 0.05, "a recoloured light changes the image");

  // A second light: one rebuild, the stock lighting.
  const vtkIdType builds = peelMapper->GetNumberOfShaderBuilds();
  for (Pipeline* p : { &stock, &peeled })
  {
    p->Renderer->AddLight(Headlight(0.3));
  }
  d = peeltest::Compare(peeltest::Grab(stock.Window), peeltest::Grab(peeled.Window));
  Check(d.Valid && d.Max == 0, "an added light: lit as the stock mapper lights it");
  const vtkIdType rebuilds = VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0) ? 1 : 0;
  Check(peelMapper->GetNumberOfShaderBuilds() == builds + rebuilds,
    "an added light rebuilds as the stock ray caster does");

  // The renderer keeps its own lights: nothing of the copies is left there.
  Check(peeled.Renderer->GetLights()->GetNumberOfItems() == 2 &&
      peeled.Renderer->GetLights()->GetItemAsObject(0) != nullptr,
    "the renderer's lights are its own after the render");
  return peeltest::Result();
}
