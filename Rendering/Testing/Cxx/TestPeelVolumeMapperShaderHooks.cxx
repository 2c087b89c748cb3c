// The peel's shader hooks, checked on altered ray-caster text. The check
// (vtkPeelHookCheck) composes the shader as the ray caster does and names
// every replacement the peel needs that found no text: on VTK's own
// template and code, none; with the sample loop changed or a tag in it
// moved, the loop; with the generated code spelled otherwise, that call.
// Rendered with such a template (the shader property's fragment code), the
// peel mapper says one error, naming the VTK version, and draws the stock
// image; a declaration tag moved elsewhere is still found.
#include "PeelMessageCapture.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkPeelHookCheck.h"
#include "vtkPeelShaderInjector.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkVersionMacros.h"

#include <map>
#include <string>

namespace
{
using peeltest::Check;
using Configuration = vtkPeelShaderInjector::Configuration;

// The ray caster's raw fragment template (GetShaderTemplate is protected).
class TemplateProbe : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static TemplateProbe* New() { VTK_STANDARD_NEW_BODY(TemplateProbe); }
  vtkTypeMacro(TemplateProbe, vtkOpenGLGPUVolumeRayCastMapper);
  std::string Fragment()
  {
    vtkNew<vtkOpenGLShaderProperty> property;
    vtkNew<vtkShader> fragment;
    fragment->SetType(vtkShader::Fragment);
    std::map<vtkShader::Type, vtkShader*> shaders;
    shaders[vtkShader::Fragment] = fragment;
    shaders[vtkShader::Vertex] = nullptr;
    shaders[vtkShader::Geometry] = nullptr;
    this->GetShaderTemplate(shaders, property);
    return fragment->GetSource();
  }
};

// A stand-in for the ray caster's generated code: every call the peel
// hooks into, as VTK 9.1 to 9.5 write them (fetch may respell the fetch).
std::string Generated(const std::string& fetch = "texture3D(in_volume[0], g_dataPos)")
{
  return "vec4 scalar = " + fetch +
    ";\n"
    "g_srcColor.a = computeOpacity(scalar);\n"
    "g_srcColor = computeColor(scalar, g_srcColor.a);\n"
    "vec4 g = computeGradient(g_dataPos, component, in_volume[0], 0);\n"
    "any(greaterThan(g_dataPos - in_texMax[0], vec3(0))) || "
    "any(lessThan(g_dataPos - in_texMin[0], vec3(0)));\n"
    "clamp(startPosTex, in_texMin[0], in_texMax[0]);\n"
    "clamp(startPosTex, in_texMax[0], in_texMin[0]);\n"
    "if (g_currentT >= g_terminatePointMax) {}\n"
    "++g_currentT;\n";
}

std::vector<std::string> Missing(const std::string& raw, const Configuration& c,
  const std::string& generated = Generated(), bool clipping = true)
{
  // The custom uniforms' declarations, as the ray caster writes them.
  std::string uniforms;
  for (const std::string& name : vtkPeelShaderInjector::GetUniformNames(c))
  {
    uniforms += "uniform int " + name + ";\n";
  }
  return vtkPeelHookCheck::Run(
    raw, nullptr, vtkPeelShaderInjector::MakeReplacements(c),
    [&](std::string& text) { text += uniforms + generated; }, clipping);
}

bool Names(const std::vector<std::string>& missing, const std::vector<std::string>& expected)
{
  if (missing != expected)
  {
    std::cout << "missing:";
    for (const std::string& name : missing)
    {
      std::cout << " [" << name << "]";
    }
    std::cout << "\n";
  }
  return missing == expected;
}

// What was said, with VTK's "ERROR" spelled so that ctest does not take the
// test's own report for a failure.
void Said(peeltest::MessageCapture* capture)
{
  for (std::string m : capture->Messages)
  {
    vtkShaderProgram::Substitute(m, "ERROR", "error", true);
    std::cout << "said: " << m << "\n";
  }
}

std::string Altered(std::string text, const std::string& from, const std::string& to)
{
  Check(vtkShaderProgram::Substitute(text, from, to, false), "the template has " + from);
  return text;
}
}

int TestPeelVolumeMapperShaderHooks(int, char*[])
{
  vtkNew<TemplateProbe> probe;
  const std::string raw = probe->Fragment();
  Check(raw.find("//VTK::CustomUniforms::Dec") != std::string::npos, "the ray caster's template");

  Configuration unshaded;
  Configuration shaded;
  shaded.Shade = true;
  shaded.SeparateTransferFunction = true;

  // VTK's own text: every hook takes effect.
  Check(Missing(raw, unshaded).empty(), "VTK's template: every hook found (unshaded)");
  Check(Missing(raw, shaded).empty(), "VTK's template: every hook found (shaded)");

  // The peel's own text never holds what a later hook looks for, so a hook
  // cannot take effect on it alone.
  for (const Configuration& c : { unshaded, shaded })
  {
    std::string injected;
    const auto hooks = vtkPeelShaderInjector::MakeReplacements(c);
    for (const auto& hook : hooks)
    {
      injected += hook.Value + "\n";
    }
    for (const auto& hook : hooks)
    {
      Check(hook.First || injected.find(hook.Original) == std::string::npos,
        "the peel's text does not hold " + hook.Original);
      // A hook on a tag keeps the tag, once: the mapper substitutes a tag
      // wherever it is written.
      if (hook.First && hook.Original.compare(0, 7, "//VTK::") == 0)
      {
        const std::size_t at = hook.Value.find(hook.Original);
        Check(at == 0 && hook.Value.find(hook.Original, 1) == std::string::npos,
          "the tag " + hook.Original + " is kept once");
      }
    }
  }

  // The clipped ray's box is the clipping code's: needed only with planes.
  std::string unclipped = Altered(Generated(),
    "clamp(startPosTex, in_texMin[0], in_texMax[0]);\n"
    "clamp(startPosTex, in_texMax[0], in_texMin[0]);\n",
    "");
  Check(Missing(raw, shaded, unclipped, false).empty(), "no clipping planes: no clipping hook");
  Check(Names(Missing(raw, shaded, unclipped, true), { "the clipped ray's box" }),
    "clipping planes: the clipping hook is named");

  // The sample loop changed (a new tag in it, as later VTKs could add).
  const std::string loopChanged = Altered(
    raw, "    //VTK::Shading::Impl\n", "    //VTK::Shading::Impl\n\n    //VTK::NewFeature::Impl\n");
  Check(Names(Missing(loopChanged, shaded), { "the sample loop" }), "a changed loop is named");
  // A tag moved inside the loop.
  std::string tagMoved = Altered(raw, "    //VTK::Shading::Impl\n\n", "");
  tagMoved = Altered(tagMoved, "    //VTK::PreComputeGradients::Impl\n",
    "    //VTK::Shading::Impl\n\n    //VTK::PreComputeGradients::Impl\n");
  Check(Names(Missing(tagMoved, shaded), { "the sample loop" }), "a moved loop tag is named");
  // A declaration tag gone, and one moved: the one gone is named, the one
  // moved is still found.
  const std::string tagGone = Altered(raw, "//VTK::DepthPeeling::Dec", "");
  Check(Names(Missing(tagGone, shaded), { "the last declaration tag" }), "a missing tag is named");
  std::string declarationMoved = Altered(raw, "//VTK::DepthPeeling::Dec\n", "");
  declarationMoved = Altered(declarationMoved, "uniform float in_bias;\n",
    "uniform float in_bias;\n//VTK::DepthPeeling::Dec\n");
  Check(Missing(declarationMoved, shaded).empty(), "a declaration tag moved is still found");
  // The generated code spelled otherwise.
  Check(Names(Missing(raw, shaded, Generated("texture(in_volume[0], g_dataPos)")),
          { "the volume fetch" }),
    "a respelled volume fetch is named");
  std::string noGradient = Generated();
  noGradient = Altered(noGradient, "computeGradient(g_dataPos, component, in_volume[0], 0)",
    "computeGradient(g_dataPos, c, in_volume[0], 0)");
  Check(Names(Missing(raw, shaded, noGradient), { "the lighting gradient" }),
    "shaded: a respelled gradient is named");
  Check(Missing(raw, unshaded, noGradient).empty(), "unshaded: the gradient is not needed");
  // The message names the VTK and every missing hook.
  const std::string message = vtkPeelHookCheck::Message({ "the sample loop", "the volume fetch" });
  Check(message.find(std::string("VTK ") + VTK_VERSION) != std::string::npos &&
      message.find("the sample loop and the volume fetch") != std::string::npos &&
      message.find("without the peel") != std::string::npos,
    "the message names the VTK version, the hooks and the stock image");

  // Rendered: one error, and the stock mapper's image with the same text.
  // (The errors are expected and captured: not copied to the log as well.)
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  auto phantom = peeltest::MakePhantom(48);
  peeltest::Scene scene(phantom, 128, 128);
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, phantom, up, 0.5);
  scene.Peel->SetAngle(120.0);
  peeltest::LookAt(scene.Renderer, phantom, 0.0, 30.0);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  peeltest::ConfigureMapper(stockMapper, phantom);
  auto stockVolume = peeltest::MakeVolume(stockMapper);
  vtkNew<vtkRenderer> stockRenderer;
  vtkNew<vtkRenderWindow> stockWindow;
  stockRenderer->AddVolume(stockVolume);
  peeltest::ConfigureWindow(stockWindow, stockRenderer, 128, 128);
  stockRenderer->GetActiveCamera()->DeepCopy(scene.Renderer->GetActiveCamera());

  auto peeled = peeltest::Grab(scene.Window);
  for (const auto& altered : { loopChanged, tagMoved })
  {
    vtkNew<peeltest::MessageCapture> capture;
    vtkOutputWindow::SetInstance(capture);
    scene.Volume->GetShaderProperty()->SetFragmentShaderCode(altered.c_str());
    stockVolume->GetShaderProperty()->SetFragmentShaderCode(altered.c_str());
    vtkSmartPointer<vtkImageData> image;
    for (int frame = 0; frame < 3; ++frame)
    {
      scene.Peel->SetAngle(120.0 + frame);
      image = peeltest::Grab(scene.Window);
    }
    vtkOutputWindow::SetInstance(nullptr);
    Said(capture);
    Check(capture->Total == 1 && capture->Count(std::string("VTK ") + VTK_VERSION) == 1 &&
        capture->Count("the sample loop") == 1,
      "altered text: one error, naming the VTK version and the loop");
    auto d = peeltest::Compare(peeltest::Grab(stockWindow), image);
    Check(d.Valid && d.Max == 0, "altered text: the stock image");
    // VTK's own template again: the peel, and the next problem is said.
    scene.Volume->GetShaderProperty()->SetFragmentShaderCode(nullptr);
    stockVolume->GetShaderProperty()->SetFragmentShaderCode(nullptr);
    scene.Peel->SetAngle(120.0);
    d = peeltest::Compare(peeled, peeltest::Grab(scene.Window));
    Check(d.Valid && d.Max == 0, "VTK's template again: the peel");
  }

  // The declaration tag moved: the peel, as with VTK's own template.
  vtkNew<peeltest::MessageCapture> capture;
  vtkOutputWindow::SetInstance(capture);
  scene.Volume->GetShaderProperty()->SetFragmentShaderCode(declarationMoved.c_str());
  scene.Peel->SetAngle(120.0);
  auto moved = peeltest::Grab(scene.Window);
  vtkOutputWindow::SetInstance(nullptr);
  Said(capture);
  Check(capture->Total == 0, "a declaration tag moved: nothing said");
  auto d = peeltest::Compare(peeled, moved);
  Check(d.Valid && d.Max == 0, "a declaration tag moved: the same peeled image");
  // VTK's own template again: the peel, with nothing said.
  scene.Volume->GetShaderProperty()->SetFragmentShaderCode(nullptr);
  d = peeltest::Compare(peeled, peeltest::Grab(scene.Window));
  Check(d.Valid && d.Max == 0, "VTK's template again: the peel");
  return peeltest::Result();
}
