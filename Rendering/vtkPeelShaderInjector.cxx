#include "vtkPeelShaderInjector.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"

#include "vtkPeelDeclarations.h"
#include "vtkPeelRayInit.h"
#include "vtkPeelRayLoop.h"
#include "vtkPeelSampling.h"
#include "vtkPeelShading.h"

vtkStandardNewMacro(vtkPeelShaderInjector);

namespace
{
// VTK 9.1's sample loop in raycasterfs.glsl, verbatim (9.2 and 9.3 have
// the same text): the "first" replacement that splits it must match it
// exactly. Its VTK:: tags are substituted by the mapper after the
// replacement, in every copy.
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

//------------------------------------------------------------------------------
std::vector<std::string> vtkPeelShaderInjector::GetUniformNames(const Configuration& c)
{
  std::vector<std::string> names = { "in_peelTexToTemplate", "in_peelTemplateToTex",
    "in_peelEmptyRaw", "in_peelGradientReach", "in_peelInverseRotation", "in_peelGradientTransform",
    "in_peelRayBoxMin", "in_peelRayBoxMax" };
  if (!c.Analytic)
  {
    names.emplace_back("in_peelTemplate");
    names.emplace_back("in_peelTemplatePoints");
    names.emplace_back("in_peelTemplateOrigin");
  }
  if (c.Analytic || c.SmoothRegions)
  {
    names.emplace_back("in_peelThesisRegions");
  }
  if (c.SeparateTransferFunction)
  {
    names.emplace_back("in_peelTransferFunction");
    names.emplace_back("in_peelOpacityUnitDistance");
  }
  if (c.Curl)
  {
    names.emplace_back("in_peelRigid");
  }
  if (c.Feature)
  {
    names.emplace_back("in_peelFeature");
    names.emplace_back("in_peelTexToFeature");
    names.emplace_back("in_peelFeatureReach");
  }
  return names;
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

  std::vector<Replacement> r;
  // "First" replacements work on the raw raycasterfs.glsl, before the
  // mapper substitutes its //VTK:: tags; the others on the generated code.
  r.push_back({ "vec3 g_terminatePos;", true,
    "vec3 g_terminatePos;\n" + defines + vtkPeelDeclarations, false });
  r.push_back({ "uniform float in_scale;", true,
    std::string(vtkPeelSampling) + vtkPeelShading + "\nuniform float in_scale;", false });
  r.push_back({ RawRayLoopHead + RawRayLoopBody + RawRayLoopTail, true, MakeRayLoop(), false });

  // The stock body's calls go through the macros that vtkPeelRayLoop.glsl
  // defines for each copy: every volume fetch of the template-aware copy
  // goes through the template-aware sampling function, and so do the
  // central differences of the lighting gradient (one function for both
  // copies: away from the templates it is the stock gradient).
  r.push_back({ "texture3D(in_volume[0], g_dataPos)", false, "PEEL_SAMPLE(g_dataPos)", true });
  r.push_back({ "computeGradient(g_dataPos, component, in_volume[0], 0)", false,
    "peelComputeGradient(g_dataPos, component, in_volume[0], 0)", true });
  r.push_back({ "g_srcColor.a = computeOpacity(scalar);", false,
    "g_srcColor.a = PEEL_OPACITY(scalar);", true });
  if (c.SeparateTransferFunction)
  {
    r.push_back({ "g_srcColor = computeColor(scalar, g_srcColor.a);", false,
      "g_srcColor = PEEL_COLOR(scalar, g_srcColor.a);", true });
  }

  // Rays run through the union of the volume box and the template box.
  r.push_back({ "g_dataPos - in_texMax[0]", false, "g_dataPos - in_peelRayBoxMax", true });
  r.push_back({ "g_dataPos - in_texMin[0]", false, "g_dataPos - in_peelRayBoxMin", true });
  r.push_back({ "startPosTex, in_texMax[0]", false, "startPosTex, in_peelRayBoxMax", true });
  r.push_back({ "startPosTex, in_texMin[0]", false, "startPosTex, in_peelRayBoxMin", true });
  // A sample that needs further evaluations holds the ray for as many
  // iterations (PEEL_ADVANCE = 0; 1 multiplies exactly, so samples away
  // from the peel lie where the stock ray's do).
  r.push_back({ "g_currentT >= g_terminatePointMax)", false,
    "(g_currentT >= g_terminatePointMax && PEEL_ADVANCE > 0.0))", true });
  r.push_back({ "++g_currentT;", false, "g_currentT += PEEL_ADVANCE;", true });

  // Custom uniforms can only be scalars, vectors and matrices: samplers are
  // declared as int (their texture unit) and retyped here.
  if (!c.Analytic)
  {
    r.push_back(
      { "uniform int in_peelTemplate;", false, "uniform sampler3D in_peelTemplate;", false });
  }
  if (c.SeparateTransferFunction)
  {
    r.push_back({ "uniform int in_peelTransferFunction;", false,
      "uniform sampler2D in_peelTransferFunction;", false });
  }
  if (c.Feature)
  {
    r.push_back(
      { "uniform int in_peelFeature;", false, "uniform sampler3D in_peelFeature;", false });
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
  const int n = c.PeelCount;
  std::vector<float> identities(16 * n, 0.f);
  for (int i = 0; i < n; ++i)
  {
    for (int d = 0; d < 4; ++d)
    {
      identities[16 * i + 5 * d] = 1.f;
    }
  }
  const std::vector<float> zeros(4 * n, 0.f);
  for (const std::string& name : GetUniformNames(c))
  {
    // Declared now with a neutral value; the mapper sets the real values
    // before every render. Per-peel values are arrays of n.
    const char* key = name.c_str();
    if (name == "in_peelTexToFeature")
    {
      uniforms->SetUniformMatrix4x4(key, identities.data());
    }
    else if (name == "in_peelTexToTemplate" || name == "in_peelTemplateToTex" ||
      name == "in_peelInverseRotation" || name == "in_peelGradientTransform")
    {
      uniforms->SetUniformMatrix4x4v(key, n, identities.data());
    }
    else if (name == "in_peelRayBoxMin" || name == "in_peelRayBoxMax")
    {
      uniforms->SetUniform3f(key, zeros.data());
    }
    else if (name == "in_peelTemplatePoints" || name == "in_peelTemplateOrigin")
    {
      uniforms->SetUniform3fv(key, n, reinterpret_cast<const float(*)[3]>(zeros.data()));
    }
    else if (name == "in_peelFeatureReach")
    {
      uniforms->SetUniform2fv(key, n, reinterpret_cast<const float(*)[2]>(zeros.data()));
    }
    else if (name == "in_peelGradientReach" || name == "in_peelThesisRegions" ||
      name == "in_peelRigid")
    {
      uniforms->SetUniform1fv(key, n, zeros.data());
    }
    else if (name == "in_peelTemplate" || name == "in_peelTransferFunction" ||
      name == "in_peelFeature")
    {
      uniforms->SetUniformi(key, 0);
    }
    else
    {
      uniforms->SetUniformf(key, name == "in_peelOpacityUnitDistance" ? 1.f : 0.f);
    }
    this->InstalledUniforms.push_back(name);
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
  os << indent << "Analytic: " << this->Current.Analytic << "\n";
  os << indent << "SmoothRegions: " << this->Current.SmoothRegions << "\n";
  os << indent << "Feature: " << this->Current.Feature << "\n";
  os << indent << "PeelCount: " << this->Current.PeelCount << "\n";
  os << indent << "Curl: " << this->Current.Curl << "\n";
}
