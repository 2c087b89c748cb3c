// A user's own shader replacement and custom uniform on the same volume keep
// working with the peel on, after it is switched off, and after the peel is
// removed: the mapper removes only its own keys.
#include "PeelTestScene.h"

#include "vtkPeelVolumeMapper.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"

#include <string>

namespace
{
int failures = 0;
void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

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
  auto phantom = peeltest::MakePhantom(48);
  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.5);
  vtkNew<vtkPeelVolumeMapper> mapper;
  mapper->SetInputConnection(phantom->GetOutputPort(0));
  auto volume = peeltest::MakeVolume(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(128, 128);
  window->AddRenderer(renderer);
  peeltest::LookAt(renderer, phantom, 0.0, 30.0);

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
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
