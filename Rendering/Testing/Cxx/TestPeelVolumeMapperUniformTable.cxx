// The peel shader's uniforms have one table (vtkPeelShaderInjector's
// uniform table), checked both ways against the GLSL:
//  - every in_peel* name in the injected text (the GLSL files and the
//    replacements) of every configuration is a row of the table, and every
//    row is used by some configuration's text;
//  - for each configuration, each uniform the table declares for it is
//    referenced by that configuration's text;
//  - rendered, each scene's custom uniforms are exactly the table's rows for
//    its configuration, every in_peel* name in the active shader text is one
//    of them, each is used beyond its declaration, and no upload was refused
//    (an upload of a row the configuration does not use is an error).
#include "PeelShaderRecorder.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkPeelShaderInjector.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProperty.h"
#include "vtkTestErrorObserver.h"
#include "vtkUniforms.h"

#include <iterator>
#include <regex>
#include <set>
#include <string>

namespace
{
using peeltest::Check;
using Configuration = vtkPeelShaderInjector::Configuration;

std::set<std::string> PeelNames(const std::string& text)
{
  std::set<std::string> names;
  const std::regex name("in_peel[A-Za-z0-9_]*");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), name); it != std::sregex_iterator();
       ++it)
  {
    names.insert(it->str());
  }
  return names;
}

std::set<std::string> TableNames(const Configuration& c)
{
  const std::vector<std::string> names = vtkPeelShaderInjector::GetUniformNames(c);
  return std::set<std::string>(names.begin(), names.end());
}

std::string Describe(const Configuration& c)
{
  return "configuration (peels " + std::to_string(c.PeelCount) + ", analytic " +
    std::to_string(c.Analytic) + ", smooth " + std::to_string(c.SmoothRegions) + ", shade " +
    std::to_string(c.Shade) + ", gradient opacity " + std::to_string(c.GradientOpacity) +
    ", separate " + std::to_string(c.SeparateTransferFunction) + ", feature " +
    std::to_string(c.Feature) + ", curl " + std::to_string(c.Curl) + ")";
}

// Occurrences of a whole name (in_peelTemplate is not in_peelTemplateToTex).
size_t Count(const std::string& text, const std::string& name)
{
  const std::regex word(name + "(?![A-Za-z0-9_])");
  return static_cast<size_t>(
    std::distance(std::sregex_iterator(text.begin(), text.end(), word), std::sregex_iterator()));
}

// Every configuration the mapper can ask for (analytic excludes smooth
// regions and curl, as the mapper decides).
std::vector<Configuration> AllConfigurations()
{
  std::vector<Configuration> all;
  for (int bits = 0; bits < 256; ++bits)
  {
    Configuration c;
    c.Analytic = bits & 1;
    c.SmoothRegions = (bits & 2) != 0;
    c.Shade = (bits & 4) != 0;
    c.SeparateTransferFunction = (bits & 8) != 0;
    c.Feature = (bits & 16) != 0;
    c.Curl = (bits & 32) != 0;
    c.PeelCount = (bits & 64) ? 3 : 1;
    c.GradientOpacity = (bits & 128) != 0;
    if (c.Analytic && (c.SmoothRegions || c.Curl))
    {
      continue;
    }
    all.push_back(c);
  }
  return all;
}

void CheckTableAgainstText()
{
  const vtkPeelShaderInjector::UniformSpec* table = vtkPeelShaderInjector::GetUniformTable();
  Check(table != nullptr, "the table's rows are indexed by their ids");
  if (!table)
  {
    return;
  }
  std::set<std::string> rows;
  for (int i = 0; i < vtkPeelShaderInjector::NumberOfUniforms; ++i)
  {
    Check(rows.insert(table[i].Name).second, std::string("one row for ") + table[i].Name);
  }
  std::set<std::string> seen;
  for (const Configuration& c : AllConfigurations())
  {
    const std::string text = vtkPeelShaderInjector::GetInjectedText(c);
    for (const std::string& name : PeelNames(text))
    {
      Check(rows.count(name) == 1, name + " (in the GLSL) has a row in the table");
      seen.insert(name);
    }
    const std::set<std::string> used = PeelNames(text);
    for (const std::string& name : TableNames(c))
    {
      Check(
        used.count(name) == 1, name + " is declared for " + Describe(c) + " and its text uses it");
    }
  }
  for (const std::string& name : rows)
  {
    Check(seen.count(name) == 1, name + " (a row of the table) is in the GLSL");
  }
}

struct RenderedCase
{
  const char* What;
  Configuration Expected;
};
}

int TestPeelVolumeMapperUniformTable(int, char*[])
{
  CheckTableAgainstText();

  peeltest::Scene scene(peeltest::MakePhantom(32), 64, 64);
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  peeltest::ShaderRecorder recorder;
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, recorder.Command);
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  peeltest::LookAt(scene.Renderer, scene.Phantom, 20.0, 30.0);
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, up, 0.4);
  scene.Peel->SetAngle(100.0);
  vtkNew<vtkPeel> second;
  const double side[3] = { 1.0, 0.0, 0.2 };
  peeltest::PlaceOnSurface(second, scene.Phantom, side, 0.3);
  second->SetAngle(70.0);
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantomPeeled(color, opacity);

  auto check = [&](const char* what, Configuration expected)
  {
    recorder.Source.clear();
    scene.Window->Render();
    scene.Window->Render();
    vtkUniforms* uniforms = scene.Volume->GetShaderProperty()->GetFragmentCustomUniforms();
    std::set<std::string> installed;
    for (int i = 0; i < uniforms->GetNumberOfUniforms(); ++i)
    {
      installed.insert(uniforms->GetNthUniformName(i));
    }
    const std::set<std::string> table = TableNames(expected);
    Check(installed == table, std::string(what) + ": the custom uniforms are the table's rows");
    const std::string text = peeltest::ActiveText(recorder.Source);
    for (const std::string& name : PeelNames(text))
    {
      Check(table.count(name) == 1, std::string(what) + ": " + name + " has a row");
    }
    for (const std::string& name : table)
    {
      Check(Count(text, name) >= 2, std::string(what) + ": " + name + " is used");
    }
    Check(!errors->GetError(), std::string(what) + ": no upload refused");
    errors->Clear();
  };

  Configuration c;
  c.Shade = true;
  c.SmoothRegions = true;
  check("default", c);
  mapper->SmoothRegionsOff();
  c.SmoothRegions = false;
  check("binary regions", c);
  mapper->SmoothRegionsOn();
  mapper->SetSamplingModeToAnalytic();
  c.Analytic = true;
  check("analytic", c);
  mapper->SetSamplingModeToTemplate();
  c.Analytic = false;
  c.SmoothRegions = true;
  mapper->SetPeeledColor(color);
  mapper->SetPeeledScalarOpacity(opacity);
  c.SeparateTransferFunction = true;
  check("separate transfer function", c);
  mapper->SetFeatureMask(scene.Phantom->GetLabelOutput());
  mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  mapper->SetAlignmentToFeature();
  c.Feature = true;
  check("feature", c);
  mapper->AddPeel(second);
  c.PeelCount = 2;
  check("two peels", c);
  second->SetTemplateTypeToCurl();
  c.Curl = true;
  check("curl", c);
  scene.Volume->GetProperty()->ShadeOff();
  c.Shade = false;
  check("no shading", c);
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0.0, 1.0);
  scene.Volume->GetProperty()->SetGradientOpacity(gradientOpacity);
  c.GradientOpacity = true;
  check("gradient opacity", c);
  return peeltest::Result();
}
