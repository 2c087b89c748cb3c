// A user's own shader replacement and custom uniform on the same volume keep
// working with the peel on, after it is switched off, and after the peel is
// removed: the mapper removes only its own keys.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkPeelVolumeMapper.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"

#include <string>

namespace
{
using peeltest::Check;

// Mean of the blue channel over the foreground.
double BlueShare(vtkImageData* image)
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  double blue = 0.0, all = 0.0;
  for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i)
  {
    blue += p->GetValue(3 * i + 2);
    all += p->GetValue(3 * i) + p->GetValue(3 * i + 1) + p->GetValue(3 * i + 2);
  }
  return all > 0.0 ? blue / all : 0.0;
}
}

int TestPeelVolumeMapperUserShader(int, char*[])
{
  peeltest::Scene scene(peeltest::MakePhantom(48), 128, 128);
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  mapper->SetPeel(nullptr);
  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, scene.Phantom, up, 0.5);
  vtkVolume* volume = scene.Volume;
  vtkRenderWindow* window = scene.Window;
  scene.Renderer->SetBackground(0.0, 0.0, 0.0);
  peeltest::LookAt(scene.Renderer, scene.Phantom, 0.0, 30.0);

  // The user's replacement: paint the final colour's blue channel with a
  // uniform of theirs.
  vtkShaderProperty* shader = volume->GetShaderProperty();
  shader->AddFragmentShaderReplacement("//VTK::RenderToImage::Exit", true,
    "//VTK::RenderToImage::Exit\n  fragOutput0.b = userBlue * fragOutput0.a;\n", false);
  shader->GetFragmentCustomUniforms()->SetUniformf("userBlue", 1.0f);

  const double plain = BlueShare(peeltest::Grab(window));
  mapper->SetPeel(peel);
  const double peeled = BlueShare(peeltest::Grab(window));
  mapper->PeelEnabledOff();
  const double disabled = BlueShare(peeltest::Grab(window));
  mapper->PeelEnabledOn();
  mapper->SetPeel(nullptr);
  const double removed = BlueShare(peeltest::Grab(window));
  std::cout << "blue share: stock " << plain << ", peel " << peeled << ", disabled " << disabled
            << ", removed " << removed << "\n";
  // The phantom preset is reddish (blue share about 0.2); the user's
  // replacement makes blue the largest channel.
  Check(plain > 0.4, "the user's replacement works without a peel");
  Check(peeled > 0.4, "the user's replacement works with the peel");
  Check(disabled > 0.4, "the user's replacement works with the peel disabled");
  Check(removed > 0.4, "the user's replacement works after the peel is removed");
  float value = 0.f;
  Check(shader->GetFragmentCustomUniforms()->GetUniformf("userBlue", value) && value == 1.f,
    "the user's uniform is kept");
  Check(shader->GetFragmentCustomUniforms()->GetNumberOfUniforms() == 1,
    "only the user's uniform is left");
  return peeltest::Result();
}
