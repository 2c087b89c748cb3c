#include "vtkPeelHookCheck.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPlaneCollection.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeTexture.h"

#include <algorithm>
#include <map>

namespace
{
bool IsHook(const vtkPeelHookCheck::Replacements& hooks, const std::string& original, bool first)
{
  return std::any_of(hooks.begin(), hooks.end(),
    [&](const vtkPeelShaderInjector::Replacement& h)
    { return h.First == first && h.Original == original; });
}

// Applies one stage's replacements (first: those on the raw template) as
// the shader build does and adds the required hooks that found nothing to
// missing.
void ApplyStage(std::string& text, vtkOpenGLShaderProperty* property,
  const vtkPeelHookCheck::Replacements& hooks, bool first, bool clipping,
  std::vector<std::string>& missing)
{
  if (property)
  {
    for (const auto& entry : property->GetAllShaderReplacements())
    {
      if (entry.first.ShaderType == vtkShader::Fragment && entry.first.ReplaceFirst == first &&
        !IsHook(hooks, entry.first.OriginalValue, first))
      {
        vtkShaderProgram::Substitute(
          text, entry.first.OriginalValue, entry.second.Replacement, entry.second.ReplaceAll);
      }
    }
  }
  for (const auto& hook : hooks)
  {
    if (hook.First == first &&
      !vtkShaderProgram::Substitute(text, hook.Original, hook.Value, hook.All) && hook.Required &&
      (clipping || !hook.OnlyWithClipping) &&
      std::find(missing.begin(), missing.end(), hook.Name) == missing.end())
    {
      missing.push_back(hook.Name);
    }
  }
}
}

//------------------------------------------------------------------------------
bool vtkPeelHookCheck::TakesEffect(vtkPeelVolumeMapper* mapper, vtkPeelShaderInjector* injector,
  vtkRenderer* ren, vtkVolume* vol, const vtkPeelShaderInjector::Configuration& configuration)
{
  // Composing the shader costs about what a build does: only again when
  // something it depends on changed.
  vtkShaderProperty* property = vol->GetShaderProperty();
  const vtkMTimeType changed =
    std::max({ property->GetShaderMTime(), vol->GetProperty()->GetMTime(), mapper->GetMTime() });
  if (this->Checked && configuration == this->Configuration && property == this->Property &&
    changed <= this->Time.GetMTime())
  {
    return this->Problem.empty();
  }

  injector->Install(property, configuration);
  std::map<vtkShader::Type, vtkShader*> shaders;
  vtkNew<vtkShader> vertex;
  vtkNew<vtkShader> fragment;
  vtkNew<vtkShader> geometry;
  vertex->SetType(vtkShader::Vertex);
  fragment->SetType(vtkShader::Fragment);
  geometry->SetType(vtkShader::Geometry);
  shaders[vtkShader::Vertex] = vertex;
  shaders[vtkShader::Fragment] = fragment;
  shaders[vtkShader::Geometry] = geometry;
  auto* glProperty = vtkOpenGLShaderProperty::SafeDownCast(property);
  mapper->GetShaderTemplate(shaders, glProperty);
  auto assembled = mapper->AssembledInputs.find(0);
  const int components = assembled != mapper->AssembledInputs.end() && assembled->second.Texture &&
      assembled->second.Texture->GetLoadedScalars()
    ? assembled->second.Texture->GetLoadedScalars()->GetNumberOfComponents()
    : 1;
  const std::vector<std::string> missing = Run(
    fragment->GetSource(), property, vtkPeelShaderInjector::MakeReplacements(configuration),
    [&](std::string& text)
    {
      fragment->SetSource(text);
      mapper->ReplaceShaderValues(shaders, ren, vol, components);
      text = fragment->GetSource();
    },
    mapper->GetClippingPlanes() && mapper->GetClippingPlanes()->GetNumberOfItems() > 0);
  if (!missing.empty())
  {
    injector->Remove();
  }

  this->Checked = true;
  this->Configuration = configuration;
  this->Property = property;
  this->Time.Modified();
  const std::string problem = missing.empty() ? std::string() : Message(missing);
  if (!problem.empty() && problem != this->Problem)
  {
    vtkErrorWithObjectMacro(mapper, << problem);
  }
  this->Problem = problem;
  return problem.empty();
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkPeelHookCheck::Run(const std::string& rawTemplate,
  vtkShaderProperty* property, const Replacements& hooks,
  const std::function<void(std::string&)>& generate, bool clipping)
{
  auto* glProperty = vtkOpenGLShaderProperty::SafeDownCast(property);
  std::vector<std::string> missing;
  std::string text = rawTemplate;
  ApplyStage(text, glProperty, hooks, true, clipping, missing);
  if (generate)
  {
    generate(text);
  }
  ApplyStage(text, glProperty, hooks, false, clipping, missing);
  return missing;
}

//------------------------------------------------------------------------------
std::string vtkPeelHookCheck::Message(const std::vector<std::string>& missing)
{
  std::string names;
  for (size_t i = 0; i < missing.size(); ++i)
  {
    names += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") + missing[i];
  }
  return std::string("The ray caster's shader in VTK ") + VTK_VERSION +
    " does not have the text the peel replaces (" + names +
    "): rendering the volume without the peel.";
}
