#include "vtkPeelShaderInjector.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"
#include "vtkVolumeMapper.h"

#include <algorithm>

#include "vtkPeelBlendHooks.h"
#include "vtkPeelDeclarations.h"
#include "vtkPeelRayInit.h"
#include "vtkPeelRayLoop.h"
#include "vtkPeelSampling.h"
#include "vtkPeelShading.h"

vtkStandardNewMacro(vtkPeelShaderInjector);

namespace
{
// The sample loop of raycasterfs.glsl, verbatim (VTK 9.1 to 9.5 have the
// same text): the "first" replacement that splits it must match it
// exactly, and the mapper checks that it did. Its VTK:: tags are substituted by the mapper after
// the replacement, in every copy.
const std::string RawRayLoopHead = "  /// For all samples along the ray\n  while (!g_exit)\n  {\n";
const std::string RawRayLoopBody = "    //VTK::Base::Impl\n\n"
                                   "    //VTK::Cropping::Impl\n\n"
                                   "    //VTK::BinaryMask::Impl\n\n"
                                   "    //VTK::CompositeMask::Impl\n\n"
                                   "    //VTK::PreComputeGradients::Impl\n\n"
                                   "    //VTK::Shading::Impl\n\n"
                                   "    //VTK::RenderToImage::Impl\n\n"
                                   "    //VTK::DepthPass::Impl\n\n"
                                   "    /// Advance ray\n"
                                   "    g_dataPos += g_dirStep;\n\n"
                                   "    //VTK::Terminate::Impl\n";
const std::string RawRayLoopTail = "  }\n";

// The ray initialisation and the split loop (vtkPeelRayLoop.glsl), each of
// its body copies the stock body, advancing by PEEL_ADVANCE steps.
std::string MakeRayLoop()
{
  std::string body = RawRayLoopBody;
  vtkShaderProgram::Substitute(
    body, "g_dataPos += g_dirStep;", "g_dataPos += PEEL_ADVANCE * g_dirStep;");
  std::string loop = vtkPeelRayLoop;
  vtkShaderProgram::Substitute(loop, "//PeelAway::RayBody\n", body);
  return std::string(vtkPeelRayInit) + loop;
}
}

//------------------------------------------------------------------------------
vtkPeelShaderInjector::vtkPeelShaderInjector() = default;

//------------------------------------------------------------------------------
vtkPeelShaderInjector::~vtkPeelShaderInjector()
{
  this->Remove();
}

namespace
{
using Configuration = vtkPeelShaderInjector::Configuration;
using Type = vtkPeelShaderInjector::UniformType;
using Spec = vtkPeelShaderInjector::UniformSpec;
bool Always(const Configuration&)
{
  return true;
}
bool TemplateMode(const Configuration& c)
{
  return !c.Analytic;
}
// One peel's template fills the whole texture: its size is the texture's,
// and only the nearest-point regions need its origin (0).
bool TemplateStack(const Configuration& c)
{
  return !c.Analytic && c.PeelCount > 1;
}
bool TemplatePlacement(const Configuration& c)
{
  return !c.Analytic && (c.PeelCount > 1 || !c.SmoothRegions);
}
bool RegionTests(const Configuration& c)
{
  return c.Analytic || c.SmoothRegions;
}
bool Separate(const Configuration& c)
{
  return c.SeparateTransferFunction;
}
bool Curl(const Configuration& c)
{
  return c.Curl;
}
bool Feature(const Configuration& c)
{
  return c.Feature;
}
bool Table2D(const Configuration& c)
{
  return c.TransferFunction2D;
}

// The one place that names the peel shader's uniforms (and the GLSL that
// uses them: TestPeelVolumeMapperUniformTable checks both ways).
const Spec UniformTable[] = {
  { vtkPeelShaderInjector::TexToTemplate, "in_peelTexToTemplate", Type::Mat4, true, 0.f, Always },
  { vtkPeelShaderInjector::TemplateToTex, "in_peelTemplateToTex", Type::Mat4, true, 0.f, Always },
  { vtkPeelShaderInjector::EmptyRaw, "in_peelEmptyRaw", Type::Vec4, false, 0.f, Always },
  { vtkPeelShaderInjector::GradientReach, "in_peelGradientReach", Type::Float, true, 0.f, Always },
  { vtkPeelShaderInjector::InverseRotation, "in_peelInverseRotation", Type::Mat4, true, 0.f,
    Always },
  { vtkPeelShaderInjector::GradientTransform, "in_peelGradientTransform", Type::Mat4, true, 0.f,
    Always },
  { vtkPeelShaderInjector::RayBoxMin, "in_peelRayBoxMin", Type::Vec3, false, 0.f, Always },
  { vtkPeelShaderInjector::RayBoxMax, "in_peelRayBoxMax", Type::Vec3, false, 0.f, Always },
  { vtkPeelShaderInjector::Template, "in_peelTemplate", Type::Sampler3D, false, 0.f, TemplateMode },
  { vtkPeelShaderInjector::TemplatePoints, "in_peelTemplatePoints", Type::Vec3, true, 0.f,
    TemplateStack },
  { vtkPeelShaderInjector::TemplateOrigin, "in_peelTemplateOrigin", Type::Vec3, true, 0.f,
    TemplatePlacement },
  { vtkPeelShaderInjector::ThesisRegions, "in_peelThesisRegions", Type::Float, true, 0.f,
    RegionTests },
  { vtkPeelShaderInjector::TransferFunction, "in_peelTransferFunction", Type::Sampler2D, false, 0.f,
    Separate },
  { vtkPeelShaderInjector::OpacityUnitDistance, "in_peelOpacityUnitDistance", Type::Float, false,
    1.f, Separate },
  { vtkPeelShaderInjector::Rigid, "in_peelRigid", Type::Float, true, 0.f, Curl },
  { vtkPeelShaderInjector::Feature, "in_peelFeature", Type::Sampler3D, false, 0.f, Feature },
  { vtkPeelShaderInjector::TexToFeature, "in_peelTexToFeature", Type::Mat4, false, 0.f, Feature },
  { vtkPeelShaderInjector::FeatureReach, "in_peelFeatureReach", Type::Vec2, true, 0.f, Feature },
  { vtkPeelShaderInjector::Visibility, "in_peelVisibility", Type::Sampler2D, false, 0.f, Table2D },
};
static_assert(
  sizeof(UniformTable) / sizeof(UniformTable[0]) == vtkPeelShaderInjector::NumberOfUniforms,
  "one row per uniform");

bool IsSampler(Type type)
{
  return type == Type::Sampler2D || type == Type::Sampler3D;
}

// The declaration VTK writes for a sampler's int, and the sampler's.
std::string IntDeclaration(const Spec& spec)
{
  return std::string("uniform int ") + spec.Name + ";";
}
std::string SamplerDeclaration(const Spec& spec)
{
  return std::string("uniform ") + (spec.Type == Type::Sampler2D ? "sampler2D " : "sampler3D ") +
    spec.Name + ";";
}
}

//------------------------------------------------------------------------------
const vtkPeelShaderInjector::UniformSpec* vtkPeelShaderInjector::GetUniformTable()
{
  for (int i = 0; i < NumberOfUniforms; ++i)
  {
    // Rows are indexed by their id.
    if (UniformTable[i].Id != i)
    {
      return nullptr;
    }
  }
  return UniformTable;
}

//------------------------------------------------------------------------------
int vtkPeelShaderInjector::GetComponentCount(UniformType type)
{
  switch (type)
  {
    case UniformType::Vec2:
      return 2;
    case UniformType::Vec3:
      return 3;
    case UniformType::Vec4:
      return 4;
    case UniformType::Mat4:
      return 16;
    default:
      return 1;
  }
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkPeelShaderInjector::GetUniformNames(const Configuration& c)
{
  std::vector<std::string> names;
  for (const Spec& spec : UniformTable)
  {
    if (spec.UsedBy(c))
    {
      names.emplace_back(spec.Name);
    }
  }
  return names;
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::PackMatrix(const double m[4][4], float values[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      values[4 * c + r] = static_cast<float>(m[r][c]);
    }
  }
}

//------------------------------------------------------------------------------
std::vector<vtkPeelShaderInjector::Replacement> vtkPeelShaderInjector::MakeReplacements(
  const Configuration& c)
{
  // Features the shader is specialised for: what a scene does not use is not
  // in its shader.
  std::string defines = "#define PEEL_COUNT " + std::to_string(c.PeelCount) + "\n";
  if (c.SeparateTransferFunction)
  {
    defines += "#define PEEL_SEPARATE_TRANSFER_FUNCTION\n";
  }
  if (c.Shade)
  {
    defines += "#define PEEL_SHADE\n";
  }
  if (c.GradientOpacity)
  {
    defines += "#define PEEL_GRADIENT_OPACITY\n";
  }
  if (c.Analytic)
  {
    defines += "#define PEEL_ANALYTIC\n";
  }
  else if (c.SmoothRegions)
  {
    defines += "#define PEEL_SMOOTH_REGIONS\n";
  }
  if (c.Feature)
  {
    defines += "#define PEEL_FEATURE\n";
  }
  if (c.Curl)
  {
    defines += "#define PEEL_CURL\n";
  }
  if (c.BinaryMask)
  {
    defines += "#define PEEL_BINARY_MASK\n";
  }
  if (c.TransferFunction2D)
  {
    defines += "#define PEEL_TRANSFER_2D\n";
  }
  defines += "#define PEEL_COMPONENTS " + std::to_string(c.Components) + "\n";
  if (c.Components > 1 && c.IndependentComponents)
  {
    defines += "#define PEEL_INDEPENDENT\n";
  }
  const bool composite = c.BlendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  const bool isosurface = c.BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  const bool slice = c.BlendMode == vtkVolumeMapper::SLICE_BLEND;
  if (isosurface)
  {
    defines += "#define PEEL_ISOSURFACE\n";
  }
  else if (slice)
  {
    defines += "#define PEEL_SLICE\n";
  }
  else if (!composite)
  {
    defines += "#define PEEL_REDUCTION\n";
  }

  std::vector<Replacement> r;
  // "First" replacements work on the raw raycasterfs.glsl, before the
  // mapper substitutes its //VTK:: tags; the others on the generated code.
  // The declarations follow the custom uniforms they use, and the sampling
  // functions the ray caster's own functions (the last of their
  // declaration tags is DepthPeeling's): both keep the tag, which the
  // mapper then substitutes as before.
  r.push_back({ "the custom uniform declarations", "//VTK::CustomUniforms::Dec", true,
    "//VTK::CustomUniforms::Dec\n" + defines + vtkPeelDeclarations, false });
  r.push_back({ "the last declaration tag", "//VTK::DepthPeeling::Dec", true,
    std::string("//VTK::DepthPeeling::Dec\n") + vtkPeelSampling + vtkPeelShading, false });
  // The sample loop has no tag around it, only inside: its text, verbatim.
  r.push_back({ "the sample loop", RawRayLoopHead + RawRayLoopBody + RawRayLoopTail, true,
    MakeRayLoop(), false });

  // The stock body's calls go through the macros that vtkPeelRayLoop.glsl
  // defines for each copy: every volume fetch of the template-aware copy
  // goes through the template-aware sampling function, and so do the
  // central differences of the lighting gradient (one function for both
  // copies: away from the templates it is the stock gradient). Lighting
  // and gradient opacity call it with the same text.
  r.push_back({ "the volume fetch", "texture3D(in_volume[0], g_dataPos)", false,
    "PEEL_SAMPLE(g_dataPos)", true });
  // Under a 2D transfer function the ray caster computes each sample's
  // gradient before its fetch, into a cache that its opacity and colour
  // read (and VTK 9.1's lighting): the stock copy keeps that; the
  // template-aware copy fills the cache from the peeled field once the
  // sample is complete (peelMoveOn). From VTK 9.2 on lighting computes its
  // own gradient under a 2D transfer function too, hooked as under a 1D
  // one; 9.1 has no such call then.
  if (c.TransferFunction2D)
  {
    r.push_back({ "the 2D transfer function's gradient",
      "g_gradients_0[0] = computeGradient(g_dataPos, 0, in_volume[0], 0);", false,
      "PEEL_PRECOMPUTE_GRADIENT;", true });
  }
  r.push_back({ "the lighting gradient", "computeGradient(g_dataPos, component, in_volume[0], 0)",
    false, "peelComputeGradient(g_dataPos, component, in_volume[0], 0)", true,
    (c.Shade || c.GradientOpacity) && !c.TransferFunction2D });
  // The binary mask is read where each sample's value comes from: the
  // stock body's test at the unpeeled position stays in the stock copy
  // (PEEL_MASK_VALUE), and the template-aware sampling reads the mask at the
  // source (vtkPeelSampling.glsl). Not required by the hook check: the ray
  // caster composes its mask's code only once it has loaded the mask, after
  // the check (TestPeelVolumeMapperShaderFeatures checks the built shader).
  if (c.BinaryMask)
  {
    r.push_back({ "the binary mask's lookup", "texture3D(in_mask, g_dataPos)", false,
      "PEEL_MASK_VALUE", true, false });
  }
  // What each blend mode's body does with its samples.
  vtkPeelBlendHooks::Append(c, r);

  // Rays run through the union of the volume box and the template box.
  r.push_back({ "the ray's exit test", "g_dataPos - in_texMax[0]", false,
    "g_dataPos - in_peelRayBoxMax", true });
  r.push_back({ "the ray's exit test", "g_dataPos - in_texMin[0]", false,
    "g_dataPos - in_peelRayBoxMin", true });
  r.push_back({ "the clipped ray's box", "startPosTex, in_texMax[0]", false,
    "startPosTex, in_peelRayBoxMax", true, true, true });
  r.push_back({ "the clipped ray's box", "startPosTex, in_texMin[0]", false,
    "startPosTex, in_peelRayBoxMin", true, true, true });
  // A sample that needs further evaluations holds the ray for as many
  // iterations (PEEL_ADVANCE = 0; 1 multiplies exactly, so samples away
  // from the peel lie where the stock ray's do).
  r.push_back({ "the step count's end", "g_currentT >= g_terminatePointMax)", false,
    "(g_currentT >= g_terminatePointMax && PEEL_ADVANCE > 0.0))", true });
  r.push_back({ "the step count", "++g_currentT;", false, "g_currentT += PEEL_ADVANCE;", true });

  // Custom uniforms can only be scalars, vectors and matrices: samplers are
  // declared as int (their texture unit) and retyped here.
  for (const Spec& spec : UniformTable)
  {
    if (IsSampler(spec.Type) && spec.UsedBy(c))
    {
      r.push_back(
        { "the custom uniforms", IntDeclaration(spec), false, SamplerDeclaration(spec), false });
    }
  }
  return r;
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::Install(vtkShaderProperty* property, const Configuration& c)
{
  if (!property)
  {
    return;
  }
  if (this->Installed && this->Property == property && this->Current == c)
  {
    return;
  }
  this->Remove();

  vtkUniforms* uniforms = property->GetFragmentCustomUniforms();
  // Declared now with a neutral value; the mapper sets the real values
  // before every render.
  for (const Spec& spec : UniformTable)
  {
    if (!spec.UsedBy(c))
    {
      continue;
    }
    const int values = spec.PerPeel ? c.PeelCount : 1;
    const int components = GetComponentCount(spec.Type);
    std::vector<float> neutral(static_cast<size_t>(values) * components, spec.Neutral);
    if (spec.Type == UniformType::Mat4)
    {
      std::fill(neutral.begin(), neutral.end(), 0.f);
      for (int i = 0; i < values; ++i)
      {
        for (int d = 0; d < 4; ++d)
        {
          neutral[16 * i + 5 * d] = 1.f;
        }
      }
    }
    this->Upload(uniforms, spec, values, neutral.data());
    this->InstalledUniforms.emplace_back(spec.Name);
  }
  this->InstalledReplacements = MakeReplacements(c);
  for (const Replacement& r : this->InstalledReplacements)
  {
    property->AddFragmentShaderReplacement(r.Original, r.First, r.Value, r.All);
  }
  this->Property = property;
  this->Current = c;
  this->Installed = true;
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::Upload(
  vtkUniforms* uniforms, const UniformSpec& spec, int count, const float* values)
{
  const char* name = spec.Name;
  if (IsSampler(spec.Type))
  {
    uniforms->SetUniformi(name, static_cast<int>(values[0]));
    return;
  }
  if (!spec.PerPeel)
  {
    switch (spec.Type)
    {
      case UniformType::Float:
        uniforms->SetUniformf(name, values[0]);
        break;
      case UniformType::Vec2:
        uniforms->SetUniform2f(name, values);
        break;
      case UniformType::Vec3:
        uniforms->SetUniform3f(name, values);
        break;
      case UniformType::Vec4:
        uniforms->SetUniform4f(name, values);
        break;
      default:
        uniforms->SetUniformMatrix4x4(name, const_cast<float*>(values));
        break;
    }
    return;
  }
  switch (spec.Type)
  {
    case UniformType::Float:
      uniforms->SetUniform1fv(name, count, values);
      break;
    case UniformType::Vec2:
      uniforms->SetUniform2fv(name, count, reinterpret_cast<const float(*)[2]>(values));
      break;
    case UniformType::Vec3:
      uniforms->SetUniform3fv(name, count, reinterpret_cast<const float(*)[3]>(values));
      break;
    case UniformType::Vec4:
      uniforms->SetUniform4fv(name, count, reinterpret_cast<const float(*)[4]>(values));
      break;
    default:
      uniforms->SetUniformMatrix4x4v(name, count, const_cast<float*>(values));
      break;
  }
}

//------------------------------------------------------------------------------
bool vtkPeelShaderInjector::Uses(Uniform id) const
{
  return this->Installed && UniformTable[id].UsedBy(this->Current);
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::SetUniform(Uniform id, const float* values)
{
  const Spec& spec = UniformTable[id];
  if (!this->Installed || !this->Property || !spec.UsedBy(this->Current) || IsSampler(spec.Type))
  {
    vtkErrorMacro("The peel shader has no value uniform " << spec.Name << " now.");
    return;
  }
  this->Upload(this->Property->GetFragmentCustomUniforms(), spec,
    spec.PerPeel ? this->Current.PeelCount : 1, values);
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::SetUniform(Uniform id, const std::vector<float>& values)
{
  const Spec& spec = UniformTable[id];
  const size_t expected =
    static_cast<size_t>(spec.PerPeel ? this->Current.PeelCount : 1) * GetComponentCount(spec.Type);
  if (values.size() != expected)
  {
    vtkErrorMacro("The uniform " << spec.Name << " takes " << expected << " floats, not "
                                 << values.size() << ".");
    return;
  }
  this->SetUniform(id, values.data());
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::SetSamplerUnit(Uniform id, int unit)
{
  const Spec& spec = UniformTable[id];
  if (!this->Installed || !this->Property || !spec.UsedBy(this->Current) || !IsSampler(spec.Type))
  {
    vtkErrorMacro("The peel shader has no sampler " << spec.Name << " now.");
    return;
  }
  this->Property->GetFragmentCustomUniforms()->SetUniformi(spec.Name, unit);
}

//------------------------------------------------------------------------------
std::string vtkPeelShaderInjector::GetInjectedText(const Configuration& c)
{
  std::string text;
  for (const Replacement& r : MakeReplacements(c))
  {
    text += r.Value + "\n";
  }
  return text;
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::Remove()
{
  if (this->Installed && this->Property)
  {
    for (const Replacement& r : this->InstalledReplacements)
    {
      this->Property->ClearFragmentShaderReplacement(r.Original, r.First);
    }
    vtkUniforms* uniforms = this->Property->GetFragmentCustomUniforms();
    for (const std::string& name : this->InstalledUniforms)
    {
      uniforms->RemoveUniform(name.c_str());
    }
  }
  this->InstalledReplacements.clear();
  this->InstalledUniforms.clear();
  this->Property = nullptr;
  this->Installed = false;
}

//------------------------------------------------------------------------------
void vtkPeelShaderInjector::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (this->Installed ? "yes" : "no") << "\n";
  os << indent << "SeparateTransferFunction: " << this->Current.SeparateTransferFunction << "\n";
  os << indent << "Shade: " << this->Current.Shade << "\n";
  os << indent << "GradientOpacity: " << this->Current.GradientOpacity << "\n";
  os << indent << "Analytic: " << this->Current.Analytic << "\n";
  os << indent << "SmoothRegions: " << this->Current.SmoothRegions << "\n";
  os << indent << "Feature: " << this->Current.Feature << "\n";
  os << indent << "PeelCount: " << this->Current.PeelCount << "\n";
  os << indent << "Curl: " << this->Current.Curl << "\n";
  os << indent << "BlendMode: " << this->Current.BlendMode << "\n";
  os << indent << "BinaryMask: " << this->Current.BinaryMask << "\n";
  os << indent << "TransferFunction2D: " << this->Current.TransferFunction2D << "\n";
  os << indent << "Components: " << this->Current.Components
     << (this->Current.IndependentComponents ? " independent" : " dependent") << "\n";
}
