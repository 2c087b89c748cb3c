// An OpenGL without float 3D textures: the mapper cannot create
// its template texture. Played here by an object-factory override of
// vtkPeelTextures whose texture creation fails, as such a driver's would
// (llvmpipe has them, so the failure cannot be had for real on this
// machine). The mapper must say so once, with an error that names the
// problem, and draw the plain volume: the stock mapper's image exactly, not a
// black window. The analytic mode needs no template texture and still
// peels. Without the override the same scene peels again.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCommand.h"
#include "vtkObjectFactory.h"
#include "vtkPeelTextures.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureObject.h" // vtkPeelTextures.h returns its textures inline
#include "vtkVersionMacros.h"

#include <string>

namespace
{
/// vtkPeelTextures on an OpenGL that cannot create float 3D textures.
class vtkPeelTexturesWithoutFloat : public vtkPeelTextures
{
public:
  static vtkPeelTexturesWithoutFloat* New();
  vtkTypeMacro(vtkPeelTexturesWithoutFloat, vtkPeelTextures);

protected:
  vtkPeelTexturesWithoutFloat() = default;
  bool CreateTemplateTexture(vtkTextureObject*, const int[3], float*) override { return false; }
};
vtkStandardNewMacro(vtkPeelTexturesWithoutFloat);

class NoFloatTexturesFactory : public vtkObjectFactory
{
public:
  static NoFloatTexturesFactory* New()
  {
    auto* factory = new NoFloatTexturesFactory;
    factory->InitializeObjectBase();
    return factory;
  }
  vtkTypeMacro(NoFloatTexturesFactory, vtkObjectFactory);
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override { return "an OpenGL without float 3D textures"; }

protected:
  NoFloatTexturesFactory()
  {
    this->RegisterOverride("vtkPeelTextures", "vtkPeelTexturesWithoutFloat", "no float 3D textures",
      1, []() -> vtkObject* { return vtkPeelTexturesWithoutFloat::New(); });
  }
};
}

int TestPeelVolumeMapperNoFloatTextures(int, char*[])
{
  using peeltest::Check;
  auto phantom = peeltest::MakePhantom(48);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  peeltest::ConfigureMapper(stockMapper, phantom);
  auto stock = peeltest::MakeVolume(stockMapper);

  vtkNew<NoFloatTexturesFactory> factory;
  vtkObjectFactory::RegisterFactory(factory);
  auto* mapper = vtkPeelVolumeMapper::New(); // its textures come from the factory
  vtkObjectFactory::UnRegisterFactory(factory);
  vtkNew<vtkPeel> peel;
  peeltest::ConfigureMapper(mapper, phantom);
  mapper->SetPeel(peel);
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.5);
  peel->SetAngle(110.0);
  auto volume = peeltest::MakeVolume(mapper);
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  mapper->AddObserver(vtkCommand::WarningEvent, errors);

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 160, 160);
  renderer->AddVolume(stock);
  peeltest::LookAt(renderer, phantom, 20.0, 40.0);
  auto expected = peeltest::Grab(window);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  renderer->ResetCameraClippingRange();
  auto image = peeltest::Grab(window);
  peeltest::Grab(window);
  peel->SetAngle(100.0);
  auto again = peeltest::Grab(window);

  const std::string message = errors->GetErrorMessage();
  std::cout << "error: " << message;
  Check(message.find("float 3D textures") != std::string::npos,
    "the error names the missing float 3D textures");
  Check(message.find("float 3D textures") == message.rfind("float 3D textures"),
    "the error is given once in this window");
  const auto d = peeltest::Compare(image, expected);
  const auto d2 = peeltest::Compare(again, expected);
  std::cout << "against the stock mapper: max " << d.Max << ", then " << d2.Max << "\n";
  const unsigned char background[3] = { 25, 25, 38 };
  Check(peeltest::CountForeground(image, background) > 1000, "the volume is drawn, not black");
  Check(d.Valid && d.Max == 0 && d2.Valid && d2.Max == 0, "the plain volume: the stock image");

  // The analytic mode reads no template texture: it peels.
  errors->Clear();
  mapper->SetSamplingModeToAnalytic();
  auto analytic = peeltest::Grab(window);
  Check(peeltest::Compare(analytic, expected).Max > 50 && errors->GetErrorMessage().empty(),
    "the analytic mode peels without the texture");
  mapper->Delete();

  // Without the override the template mode peels again.
  vtkNew<vtkPeelVolumeMapper> normal;
  peeltest::ConfigureMapper(normal, phantom);
  normal->SetPeel(peel);
  volume->SetMapper(normal);
  auto peeled = peeltest::Grab(window);
  Check(peeltest::Compare(peeled, expected).Max > 50, "with float 3D textures the peel is drawn");
  return peeltest::Result();
}
