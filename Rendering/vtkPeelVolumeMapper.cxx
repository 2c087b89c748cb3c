#include "vtkPeelVolumeMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPeel.h"
#include "vtkPeelCameraOrientation.h"
#include "vtkPeelContexts.h"
#include "vtkPeelDirectionFold.h"
#include "vtkPeelHookCheck.h"
#include "vtkPeelInputCheck.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelProxyGeometry.h"
#include "vtkPeelShaderInjector.h"
#include "vtkPeelStack.h"
#include "vtkPeelSteadyLights.h"
#include "vtkPeelTextures.h"
#include "vtkPeelUniformUpload.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeTexture.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkPeelVolumeMapper);
vtkCxxSetObjectMacro(vtkPeelVolumeMapper, PeeledColor, vtkColorTransferFunction);
vtkCxxSetObjectMacro(vtkPeelVolumeMapper, PeeledScalarOpacity, vtkPiecewiseFunction);

/// What one render's preparation steps hand on: the volume's texture and
/// block, texture coordinates (what the shader marches in) <-> data space,
/// the shader's configuration and the ray box.
struct vtkPeelVolumeMapper::RenderState
{
  vtkVolumeTexture* Texture = nullptr;
  vtkVolumeTexture::VolumeBlock* Block = nullptr;
  vtkNew<vtkMatrix4x4> TexToData;
  vtkNew<vtkMatrix4x4> DataToTex;
  /// Per active peel, packed for the shader: texture <-> template space.
  std::vector<float> TexToTemplates;
  std::vector<float> TemplateToTexs;
  vtkPeelShaderInjector::Configuration Configuration;
  float RayBoxMin[3] = { 0.f, 0.f, 0.f };
  float RayBoxMax[3] = { 0.f, 0.f, 0.f };
};

//------------------------------------------------------------------------------
vtkPeelVolumeMapper::vtkPeelVolumeMapper()
  : Peels(nullptr)
  , PeelEnabled(true)
  , PeeledColor(nullptr)
  , PeeledScalarOpacity(nullptr)
  , EmptyValue(std::nan(""))
  , SamplingMode(Template)
  , SmoothRegions(true)
  , Alignment(vtkPeelFeatureField::Axis)
  , NumberOfShaderBuilds(0)
  , PeelBounds{ 0, 0, 0, 0, 0, 0 }
  , ProxyGeometry(new vtkPeelProxyGeometry)
  , DirectionFold(new vtkPeelDirectionFold)
  , ShaderUpdated(false)
  , Partitioned(false)
{
  // The ray caster fires UpdateShaderEvent on every render that reuses its
  // shader, and not on the render that builds it: that counts the builds.
  vtkNew<vtkCallbackCommand> onShaderUpdate;
  onShaderUpdate->SetClientData(this);
  onShaderUpdate->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkPeelVolumeMapper*>(self)->ShaderUpdated = true; });
  this->ShaderObserver = this->AddObserver(vtkCommand::UpdateShaderEvent, onShaderUpdate);
  // The textures' errors (a template the GPU cannot hold) are the mapper's.
  this->Contexts = new vtkPeelContexts(this);
  this->SteadyLights = new vtkPeelSteadyLights;
  this->HookCheck = new vtkPeelHookCheck;
  this->SetPeels(nullptr);
}

//------------------------------------------------------------------------------
vtkPeelVolumeMapper::~vtkPeelVolumeMapper()
{
  vtkPeelStack::Hold(this, this->Peels, this->PeelsObserver, nullptr);
  delete this->ProxyGeometry;
  delete this->DirectionFold;
  delete this->Contexts;
  delete this->SteadyLights;
  delete this->HookCheck;
  this->SetPeeledColor(nullptr);
  this->SetPeeledScalarOpacity(nullptr);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::SetPeels(vtkPeelStack* peels)
{
  // The ray caster rebuilds its shader whenever the mapper is modified, so
  // the mapper is modified on a change of membership (Hold's observer) or of
  // stack, never when a peel moves.
  if (vtkPeelStack::Hold(
        this, this->Peels, this->PeelsObserver, peels ? peels : vtkNew<vtkPeelStack>().Get()))
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkPeelVolumeMapper::GetSamplingModeAsString()
{
  return this->SamplingMode == Analytic ? "Analytic" : "Template";
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::UseFeature(vtkOpenGLRenderWindow* window)
{
  if (this->Alignment != vtkPeelFeatureField::Feature)
  {
    this->FeatureProblem.clear();
    return false;
  }
  std::string problem = this->FeatureField->Check(vtkImageData::SafeDownCast(this->GetInput()));
  if (problem.empty() && !this->Textures->UpdateFeature(window, this->FeatureField->GetField()))
  {
    problem = "its texture could not be created";
  }
  if (!problem.empty())
  {
    if (problem != this->FeatureProblem)
    {
      vtkErrorMacro(
        "Rendering the peel axis-aligned, not aligned with the feature: " << problem << ".");
      this->FeatureProblem = problem;
    }
    return false;
  }
  this->FeatureProblem.clear();
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkPeelVolumeMapper::GetNumberOfTemplateUploads()
{
  return this->Contexts->GetNumberOfTemplateUploads();
}

//------------------------------------------------------------------------------
double* vtkPeelVolumeMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  // The ray caster's copy of a turned image has no direction (see
  // vtkPeelDirectionFold): the input's own bounds are the volume's.
  auto* image = vtkImageData::SafeDownCast(this->GetInput());
  if (bounds && image && !image->GetDirectionMatrix()->IsIdentity())
  {
    image->GetBounds(this->Bounds);
    bounds = this->Bounds;
  }
  if (this->Peels->GetNumberOfPeels() == 0 || !this->PeelEnabled || !bounds)
  {
    return bounds;
  }
  this->Peels->GetViewIndependentPeeledBounds(bounds, this->PeelBounds);
  return this->PeelBounds;
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::SetPartitions(unsigned short x, unsigned short y, unsigned short z)
{
  this->Partitioned = static_cast<int>(x) * y * z > 1;
  this->Superclass::SetPartitions(x, y, z);
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::CanPeel(vtkVolume* vol)
{
  const std::string error = vtkPeelInputCheck::PeelInputError(this, vol);
  const std::string problem = error.empty() ? vtkPeelInputCheck::PeelProblem(this, vol) : error;
  if (problem.empty())
  {
    this->LastWarning.clear();
    return true;
  }
  if (problem != this->LastWarning && !error.empty())
  {
    vtkErrorMacro("Rendering without the peel: " << problem << ".");
  }
  else if (problem != this->LastWarning)
  {
    vtkWarningMacro("Rendering without the peel: " << problem << ".");
  }
  this->LastWarning = problem;
  return false;
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::PreparePeel(vtkRenderer* ren, vtkVolume* vol)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->Textures = this->Contexts->GetTextures(window);
  RenderState state;
  if (!window || !this->PrepareFrames(ren, vol, state) || !this->CollectPeels(ren, vol, state) ||
    !this->Configure(window, vol, state) ||
    !this->HookCheck->TakesEffect(this, this->Injector, ren, vol, state.Configuration))
  {
    return false;
  }
  this->ProxyGeometry->Install(state.Texture, state.Block, this->ActivePeels,
    this->DirectionFold->GetGridToData(), state.DataToTex, state.RayBoxMin, state.RayBoxMax);
  this->Injector->Install(vol->GetShaderProperty(), state.Configuration);
  this->UploadUniforms(vol, state);
  // Bound until the render ends.
  this->Textures->Activate(state.Configuration, this->Injector);
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::PrepareFrames(vtkRenderer* ren, vtkVolume* vol, RenderState& state)
{
  if (!this->PreLoadData(ren, vol))
  {
    return false;
  }
  auto input = this->AssembledInputs.find(0);
  if (input == this->AssembledInputs.end() || !input->second.Texture)
  {
    return false;
  }
  state.Texture = input->second.Texture;
  state.Block = state.Texture->GetCurrentBlock();
  if (!state.Block)
  {
    return false;
  }
  this->ProxyGeometry->Capture(state.Block);
  vtkNew<vtkMatrix4x4> pointToCell;
  vtkMatrix4x4::Invert(state.Texture->CellToPointMatrix, pointToCell);
  vtkNew<vtkMatrix4x4> texToGrid;
  vtkMatrix4x4::Multiply4x4(state.Block->TextureToDataset, pointToCell, texToGrid);
  vtkNew<vtkMatrix4x4> gridToData;
  vtkPeelMatrix::FromGlm(this->DirectionFold->GetGridToData(), gridToData);
  vtkMatrix4x4::Multiply4x4(gridToData, texToGrid, state.TexToData);
  vtkMatrix4x4::Invert(state.TexToData, state.DataToTex);
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::CollectPeels(vtkRenderer* ren, vtkVolume* vol, RenderState& state)
{
  // Each peel is oriented for the view and left out (with an error, said
  // once) where it has no usable matrix, also in the shader's float
  // precision.
  const int count = this->Peels->GetNumberOfPeels();
  const bool several = count > 1;
  std::string problem;
  this->ActivePeels.clear();
  for (int i = 0; i < count; ++i)
  {
    vtkPeel* peel = this->Peels->GetPeel(i);
    const std::string which = several ? "peel " + std::to_string(i) : std::string("its");
    const std::string leaving =
      several ? "Leaving out " + which + ": its" : std::string("Rendering without the peel: its");
    if (!vtkPeelCameraOrientation::OrientPeel(peel, ren, this->DirectionFold->User(vol)))
    {
      problem += leaving +
        " template matrix is not finite and invertible (check the normal, half extents and "
        "fixed matrix). ";
      continue;
    }
    vtkNew<vtkMatrix4x4> dataToTemplate;
    vtkMatrix4x4::Invert(peel->GetTemplateMatrix(), dataToTemplate);
    vtkNew<vtkMatrix4x4> texToTemplate;
    vtkMatrix4x4::Multiply4x4(dataToTemplate, state.TexToData, texToTemplate);
    vtkNew<vtkMatrix4x4> templateToTex;
    vtkMatrix4x4::Multiply4x4(state.DataToTex, peel->GetTemplateMatrix(), templateToTex);
    if (!vtkPeelMatrix::FitsFloat(texToTemplate) || !vtkPeelMatrix::FitsFloat(templateToTex))
    {
      problem += leaving +
        " template matrix is too small or too large for the shader's float precision (template "
        "box half extents relative to the volume beyond 1e-30 or 1e30?). ";
      continue;
    }
    this->ActivePeels.push_back(peel);
    state.TexToTemplates.resize(state.TexToTemplates.size() + 16);
    vtkPeelUniformUpload::PackMatrix(
      texToTemplate, state.TexToTemplates.data() + state.TexToTemplates.size() - 16);
    state.TemplateToTexs.resize(state.TemplateToTexs.size() + 16);
    vtkPeelUniformUpload::PackMatrix(
      templateToTex, state.TemplateToTexs.data() + state.TemplateToTexs.size() - 16);
  }
  if (!problem.empty() && problem != this->PeelProblem)
  {
    problem.pop_back();
    vtkErrorMacro(<< problem);
    problem += " ";
  }
  this->PeelProblem = problem;
  return !this->ActivePeels.empty();
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::Configure(
  vtkOpenGLRenderWindow* window, vtkVolume* vol, RenderState& state)
{
  vtkPeelShaderInjector::Configuration& configuration = state.Configuration;
  // The analytic mode has the rigid peel only: a curling peel needs its template.
  bool curl = false;
  for (vtkPeel* peel : this->ActivePeels)
  {
    curl = curl || !peel->IsRigid();
  }
  const bool analytic = this->SamplingMode == Analytic && !curl;
  if (this->SamplingMode == Analytic && curl && !this->AnalyticCurlWarned)
  {
    vtkWarningMacro("The analytic mode has the rigid peel only, and a peel curls: rendering in "
                    "Template mode.");
  }
  this->AnalyticCurlWarned = this->SamplingMode == Analytic && curl;
  std::vector<vtkImageData*> templates;
  for (vtkPeel* peel : this->ActivePeels)
  {
    templates.push_back(peel->GetTemplate());
  }
  if (!analytic && !this->Textures->UpdateTemplates(window, templates))
  {
    return false;
  }

  configuration.Analytic = analytic;
  configuration.SmoothRegions = this->SmoothRegions && !analytic;
  vtkVolumeProperty* property = vol->GetProperty();
  // Lighting, gradient opacity and the flap's own transfer function are
  // composite, isosurface and slice blending's (the ray caster shades only
  // there); the other modes reduce scalar values.
  const int blend = this->GetBlendMode();
  const bool shadedMode =
    blend == COMPOSITE_BLEND || blend == ISOSURFACE_BLEND || blend == SLICE_BLEND;
  configuration.BlendMode = blend;
  configuration.Shade = shadedMode && property->GetShade(0) != 0;
  // A 2D transfer function reads the gradient's magnitude in every mode.
  configuration.TransferFunction2D =
    property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D;
  // As the ray caster decides whether its gradient carries a magnitude.
  configuration.GradientOpacity = (shadedMode || configuration.TransferFunction2D) &&
    (property->HasGradientOpacity(0) || property->HasLabelGradientOpacity()) &&
    !property->GetDisableGradientOpacity(0);
  configuration.SeparateTransferFunction =
    shadedMode && (this->PeeledColor != nullptr || this->PeeledScalarOpacity != nullptr);
  configuration.Feature = this->UseFeature(window);
  configuration.PeelCount = static_cast<int>(this->ActivePeels.size());
  configuration.Curl = curl;
  configuration.BinaryMask = this->MaskInput && this->MaskType == BinaryMaskType;
  vtkDataArray* loaded = state.Texture->GetLoadedScalars();
  configuration.Components = loaded ? loaded->GetNumberOfComponents() : 1;
  configuration.IndependentComponents = property->GetIndependentComponents() != 0;
  if (configuration.TransferFunction2D &&
    !this->Textures->UpdateVisibility(window, property->GetTransferFunction2D(0),
      property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION))
  {
    return false;
  }
  if (configuration.SeparateTransferFunction)
  {
    const double range[2] = { state.Texture->ScalarRange[0][0], state.Texture->ScalarRange[0][1] };
    vtkColorTransferFunction* color =
      this->PeeledColor ? this->PeeledColor : property->GetRGBTransferFunction(0);
    vtkPiecewiseFunction* opacity =
      this->PeeledScalarOpacity ? this->PeeledScalarOpacity : property->GetScalarOpacity(0);
    if (!this->Textures->UpdateTransferFunction(window, color, opacity, range))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::UploadUniforms(vtkVolume* vol, RenderState& state)
{
  const vtkPeelShaderInjector::Configuration& configuration = state.Configuration;
  vtkPeelShaderInjector* shader = this->Injector;
  shader->SetUniform(vtkPeelShaderInjector::TexToTemplate, state.TexToTemplates);
  shader->SetUniform(vtkPeelShaderInjector::TemplateToTex, state.TemplateToTexs);

  // The raw texture value of each component that reads as the empty value
  // after the ray caster's scale and bias (which map the component's range
  // to [0, 1]); the default empty value is each component's minimum. One
  // component fills all four, as a one-component sample is read.
  vtkVolumeTexture* texture = state.Texture;
  float emptyRaw[4];
  for (int c = 0; c < 4; ++c)
  {
    const int from = c < configuration.Components ? c : 0;
    const float* range = texture->ScalarRange[from];
    const double empty = std::isnan(this->EmptyValue) ? range[0] : this->EmptyValue;
    const double normalised =
      range[1] > range[0] ? (empty - range[0]) / (range[1] - range[0]) : 0.0;
    emptyRaw[c] = static_cast<float>((normalised - texture->Bias[from]) / texture->Scale[from]);
  }
  shader->SetUniform(vtkPeelShaderInjector::EmptyRaw, emptyRaw);
  double spacing[3];
  vtkImageData::SafeDownCast(this->GetInput())->GetSpacing(spacing);
  vtkPeelUniformUpload::GradientRule(shader, this->ActivePeels,
    glm::inverse(this->DirectionFold->GetGridToData()), spacing,
    this->SamplingMode == Template && !this->SmoothRegions, configuration.Feature);
  shader->SetUniform(vtkPeelShaderInjector::RayBoxMin, state.RayBoxMin);
  shader->SetUniform(vtkPeelShaderInjector::RayBoxMax, state.RayBoxMax);

  if (configuration.Analytic || configuration.SmoothRegions)
  {
    shader->SetUniform(vtkPeelShaderInjector::ThesisRegions,
      vtkPeelUniformUpload::PerPeel(
        this->ActivePeels, [](vtkPeel* peel) { return peel->GetThesisRegions() ? 1.f : 0.f; }));
  }
  if (configuration.Curl)
  {
    shader->SetUniform(vtkPeelShaderInjector::Rigid,
      vtkPeelUniformUpload::PerPeel(
        this->ActivePeels, [](vtkPeel* peel) { return peel->IsRigid() ? 1.f : 0.f; }));
  }
  if (!configuration.Analytic)
  {
    const int active = configuration.PeelCount;
    std::vector<float> origins(3 * active), points(3 * active);
    for (int i = 0; i < active; ++i)
    {
      int origin[3], n[3];
      this->Textures->GetTemplatePlacement(i, origin, n);
      std::copy(origin, origin + 3, origins.begin() + 3 * i);
      std::copy(n, n + 3, points.begin() + 3 * i);
    }
    for (const auto& row : { std::make_pair(vtkPeelShaderInjector::TemplateOrigin, &origins),
           std::make_pair(vtkPeelShaderInjector::TemplatePoints, &points) })
    {
      if (shader->Uses(row.first))
      {
        shader->SetUniform(row.first, *row.second);
      }
    }
  }
  if (configuration.SeparateTransferFunction)
  {
    const float unitDistance =
      static_cast<float>(vol->GetProperty()->GetScalarOpacityUnitDistance(0));
    shader->SetUniform(vtkPeelShaderInjector::OpacityUnitDistance, &unitDistance);
  }
  if (configuration.Feature)
  {
    vtkPeelUniformUpload::FeatureFrame(shader, this->FeatureField->GetMask(), state.TexToData);
  }
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::OrientPeel(vtkPeel* peel, vtkRenderer* ren, vtkProp3D* prop)
{
  return vtkPeelCameraOrientation::OrientPeel(peel, ren, prop);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::Update(int port)
{
  // Without an input the executive errs on every call, and vtkVolume
  // updates its mapper on every frame: said once here instead.
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    this->Superclass::Update(port);
    return;
  }
  this->SayDrawProblem(vtkPeelInputCheck::DrawProblem(this, nullptr, nullptr));
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // VTK's own checks say their problem on every frame (and one view never
  // finishes): what the ray caster cannot draw is said once, until it
  // changes, and nothing is drawn. Scalars with fewer values than the image
  // has points would be read past their end, by the stock ray caster too.
  // VTK's ray caster sets up a label map's tables only when it initialises
  // its resources: a mask given or retyped after a frame needs them again.
  if (ren &&
    (this->MaskInput != this->LastMask ||
      (this->MaskInput && this->MaskType != this->LastMaskType)))
  {
    this->ReleaseGraphicsResources(ren->GetRenderWindow());
  }
  this->LastMask = this->MaskInput;
  this->LastMaskType = this->MaskType;
  if (!this->SayDrawProblem(vtkPeelInputCheck::DrawProblem(this, ren, vol)))
  {
    this->Superclass::Render(
      ren, this->DirectionFold->Stand(vol, vtkImageData::SafeDownCast(this->GetInput())));
  }
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::SayDrawProblem(const std::string& problem)
{
  if (!problem.empty() && problem != this->DrawProblem)
  {
    vtkErrorMacro(<< problem);
  }
  this->DrawProblem = problem;
  return !problem.empty();
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  this->InRender = true;
  this->DirectionFold->Align(this->GetTransformedInput(0));
  this->Injector = this->Contexts->GetInjector(vol->GetShaderProperty());
  const bool peel = this->Peels->GetNumberOfPeels() > 0 && this->PeelEnabled &&
    this->CanPeel(vol) && this->PreparePeel(ren, vol);
  if (!peel && this->Injector->IsInstalled())
  {
    // Back to the stock shader and the volume's own proxy box.
    this->Injector->Remove();
    auto assembled = this->AssembledInputs.find(0);
    if (assembled != this->AssembledInputs.end() && assembled->second.Texture)
    {
      this->ProxyGeometry->Restore(assembled->second.Texture);
    }
  }

  this->ShaderUpdated = false;
  this->SteadyLights->Begin(ren);
  this->Superclass::GPURender(ren, vol);
  this->SteadyLights->End();
  if (!this->ShaderUpdated)
  {
    ++this->NumberOfShaderBuilds;
  }

  if (peel)
  {
    // This render's textures (PreparePeel took this window's).
    this->Textures->Deactivate();
  }
  this->InRender = false;
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  // The ray caster keeps its own resources in one window at a time and
  // frees them from the last one (calling this again, nested, with that
  // window) when it moves to another or is released: those calls say
  // nothing of the peel's textures in that window, which stays open.
  const bool nested = this->InRender || this->InRelease;
  if (!nested)
  {
    this->Contexts->Release(window);
  }
  this->InRelease = true;
  this->Superclass::ReleaseGraphicsResources(window);
  this->InRelease = nested && this->InRelease;
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Peels:\n";
  this->Peels->PrintSelf(os, indent.GetNextIndent());
  os << indent << "PeelEnabled: " << (this->PeelEnabled ? "On" : "Off") << "\n";
  os << indent << "PeeledColor: " << this->PeeledColor << "\n";
  os << indent << "PeeledScalarOpacity: " << this->PeeledScalarOpacity << "\n";
  os << indent << "EmptyValue: " << this->EmptyValue << "\n";
  os << indent << "SamplingMode: " << this->GetSamplingModeAsString() << "\n";
  os << indent << "SmoothRegions: " << (this->SmoothRegions ? "On" : "Off") << "\n";
  os << indent << "Alignment: " << this->GetAlignmentAsString() << "\n";
  os << indent << "FeatureField:\n";
  this->FeatureField->PrintSelf(os, indent.GetNextIndent());
  os << indent << "NumberOfShaderBuilds: " << this->NumberOfShaderBuilds << "\n";
}
