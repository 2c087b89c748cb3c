#include "vtkPeelVolumeMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPeel.h"
#include "vtkPeelMath.h"
#include "vtkPeelShaderInjector.h"
#include "vtkPeelStack.h"
#include "vtkPeelTextures.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeTexture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkPeelVolumeMapper);
vtkCxxSetObjectMacro(vtkPeelVolumeMapper, PeeledColor, vtkColorTransferFunction);
vtkCxxSetObjectMacro(vtkPeelVolumeMapper, PeeledScalarOpacity, vtkPiecewiseFunction);

namespace
{
// Custom matrix uniforms are uploaded row by row with transpose = GL_FALSE,
// so GLSL sees the transpose of what is stored: store the transpose.
void SetMatrixUniform(vtkUniforms* uniforms, const char* name, vtkMatrix4x4* m)
{
  float values[16];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      values[4 * c + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
  uniforms->SetUniformMatrix4x4(name, values);
}

// As SetMatrixUniform, for one matrix of an array (16 floats at values).
void StoreMatrix(const double m[4][4], float* values)
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      values[4 * c + r] = static_cast<float>(m[r][c]);
    }
  }
}

void StoreMatrix(vtkMatrix4x4* m, float* values)
{
  StoreMatrix(m->Element, values);
}

// Whether every entry survives the conversion to the shader's float.
bool FitsFloat(vtkMatrix4x4* m)
{
  for (int i = 0; i < 16; ++i)
  {
    const double v = m->GetElement(i / 4, i % 4);
    if (!(std::abs(v) <= 1e30))
    {
      return false;
    }
  }
  return true;
}

// At least two points along every axis: something the peel can cut.
bool IsVolume(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  return dims[0] > 1 && dims[1] > 1 && dims[2] > 1;
}

bool HasPositiveSpacing(vtkImageData* image)
{
  const double* spacing = image->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(spacing[axis] > 0.0) || !std::isfinite(spacing[axis]))
    {
      return false;
    }
  }
  return true;
}

// Axis-aligned box of 8 points (x fastest, as vtkVolumeTexture orders them).
void BoxCorners(const double bounds[6], double corners[24])
{
  for (int i = 0; i < 8; ++i)
  {
    corners[3 * i + 0] = bounds[(i & 1) ? 1 : 0];
    corners[3 * i + 1] = bounds[(i & 2) ? 3 : 2];
    corners[3 * i + 2] = bounds[(i & 4) ? 5 : 4];
  }
}

void CornerBounds(const double corners[24], double bounds[6])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = VTK_DOUBLE_MAX;
    bounds[2 * axis + 1] = -VTK_DOUBLE_MAX;
    for (int i = 0; i < 8; ++i)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], corners[3 * i + axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], corners[3 * i + axis]);
    }
  }
}
}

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
  , OriginalGeometry{}
  , InstalledGeometry{}
  , ShaderUpdated(false)
  , Partitioned(false)
  , TemplateActive(false)
  , FeatureActive(false)
{
  // The ray caster fires UpdateShaderEvent on every render that reuses its
  // shader, and not on the render that builds it: that counts the builds.
  vtkNew<vtkCallbackCommand> onShaderUpdate;
  onShaderUpdate->SetClientData(this);
  onShaderUpdate->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkPeelVolumeMapper*>(self)->ShaderUpdated = true; });
  this->ShaderObserver = this->AddObserver(vtkCommand::UpdateShaderEvent, onShaderUpdate);
  // The textures' errors (a template the GPU cannot hold) are the mapper's.
  vtkNew<vtkCallbackCommand> onTextureError;
  onTextureError->SetClientData(this);
  onTextureError->SetCallback(
    [](vtkObject*, unsigned long, void* self, void* message)
    {
      // The event carries VTK's whole report ("ERROR: In file, line ...\n
      // class (address): text"): keep the text.
      std::string text = message ? static_cast<const char*>(message) : "";
      const std::size_t at = text.find("): ");
      text = at == std::string::npos ? text : text.substr(at + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      vtkErrorWithObjectMacro(
        static_cast<vtkPeelVolumeMapper*>(self), "Rendering without the peel: " << text);
    });
  this->Textures->AddObserver(vtkCommand::ErrorEvent, onTextureError);
  this->SetPeels(nullptr);
}

//------------------------------------------------------------------------------
vtkPeelVolumeMapper::~vtkPeelVolumeMapper()
{
  vtkPeelStack::Hold(this, this->Peels, this->PeelsObserver, nullptr);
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
void vtkPeelVolumeMapper::SetPeel(vtkPeel* peel)
{
  this->Peels->SetPeel(peel);
}

//------------------------------------------------------------------------------
vtkPeel* vtkPeelVolumeMapper::GetPeel(int i)
{
  return this->Peels->GetPeel(i);
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::AddPeel(vtkPeel* peel)
{
  return this->Peels->AddPeel(peel);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::RemovePeel(vtkPeel* peel)
{
  this->Peels->RemovePeel(peel);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::RemoveAllPeels()
{
  this->Peels->RemoveAllPeels();
}

//------------------------------------------------------------------------------
int vtkPeelVolumeMapper::GetNumberOfPeels()
{
  return this->Peels->GetNumberOfPeels();
}

//------------------------------------------------------------------------------
const char* vtkPeelVolumeMapper::GetSamplingModeAsString()
{
  return this->SamplingMode == Analytic ? "Analytic" : "Template";
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::SetFeatureMask(vtkImageData* mask)
{
  // Not this->Modified(): the ray caster rebuilds its shader whenever the
  // mapper is modified, and a new mask or label only needs a texture upload
  // (the field's own modification time triggers it).
  this->FeatureField->SetMask(mask);
}

//------------------------------------------------------------------------------
vtkImageData* vtkPeelVolumeMapper::GetFeatureMask()
{
  return this->FeatureField->GetMask();
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::SetFeatureLabel(int label)
{
  // Not this->Modified(), as for the mask.
  this->FeatureField->SetLabel(label);
}

//------------------------------------------------------------------------------
int vtkPeelVolumeMapper::GetFeatureLabel()
{
  return this->FeatureField->GetLabel();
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
  return this->Textures->GetNumberOfTemplateUploads();
}

//------------------------------------------------------------------------------
double* vtkPeelVolumeMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  if (this->Peels->GetNumberOfPeels() == 0 || !this->PeelEnabled || !bounds)
  {
    return bounds;
  }
  // Each peel shows what the peels below it show: grow in their order.
  std::copy(bounds, bounds + 6, this->PeelBounds);
  for (int i = 0; i < this->Peels->GetNumberOfPeels(); ++i)
  {
    GrowBoundsForPeel(this->Peels->GetPeel(i), this->PeelBounds);
  }
  return this->PeelBounds;
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::GrowBoundsForPeel(vtkPeel* peel, double bounds[6])
{
  double box[6];
  if (peel->GetOrientationMode() == vtkPeel::Fixed)
  {
    peel->GetPeeledBounds(bounds, box);
  }
  else
  {
    // The view-dependent box turns about the normal as the camera moves:
    // bound it by the sphere around its centre that holds every turn. The
    // flap moves material about the hinge through the centre, stretching
    // distances from it by at most the box's aspect ratio: a box far larger
    // than the volume shows nothing beyond that.
    // A screen-aligned box's centre turns about the surface point too.
    const double* p = peel->GetSurfacePoint();
    const double* n = peel->GetNormal();
    const double* s = peel->GetHalfExtents();
    const bool screen = peel->GetOrientationMode() == vtkPeel::ScreenAligned;
    const double d = screen ? 0.0 : peel->GetDepth();
    double radius = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) +
      (screen ? std::abs(peel->GetDepth()) : 0.0);
    const double c[3] = { p[0] - d * n[0], p[1] - d * n[1], p[2] - d * n[2] };
    double reach = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      double r2 = 0.0;
      for (int axis = 0; axis < 3; ++axis)
      {
        const double v = bounds[2 * axis + ((corner >> axis) & 1)] - c[axis];
        r2 += v * v;
      }
      reach = std::max(reach, std::sqrt(r2));
    }
    const double stretch = std::max({ s[0], s[1], s[2] }) / std::min({ s[0], s[1], s[2] });
    radius = std::min(radius, stretch * reach);
    for (int axis = 0; axis < 3; ++axis)
    {
      box[2 * axis] = c[axis] - radius;
      box[2 * axis + 1] = c[axis] + radius;
    }
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (std::isfinite(box[2 * axis]) && std::isfinite(box[2 * axis + 1]))
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], box[2 * axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], box[2 * axis + 1]);
    }
  }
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
  std::string problem;
  vtkDataSet* input = this->GetInput();
  int cellFlag = 0;
  vtkDataArray* scalars = input ? vtkAbstractMapper::GetScalars(input, this->ScalarMode,
                                    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag)
                                : nullptr;
  if (!vtkImageData::SafeDownCast(input))
  {
    problem = "the input is not a vtkImageData";
  }
  else if (!scalars)
  {
    problem = "the input has no scalars";
  }
  else if (scalars->GetNumberOfComponents() != 1)
  {
    problem = "the scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
      " components and the peel needs one";
  }
  else if (!IsVolume(vtkImageData::SafeDownCast(input)))
  {
    int dims[3];
    vtkImageData::SafeDownCast(input)->GetDimensions(dims);
    problem = "the input is a 2D image (" + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + ") and the peel needs a volume";
  }
  else if (!HasPositiveSpacing(vtkImageData::SafeDownCast(input)))
  {
    std::ostringstream spacing;
    const double* s = vtkImageData::SafeDownCast(input)->GetSpacing();
    spacing << "the input's spacing must be positive and finite; it is (" << s[0] << ", " << s[1]
            << ", " << s[2] << ")";
    problem = spacing.str();
  }
  else if (this->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    problem = "only composite blending is supported";
  }
  else if (this->Partitioned)
  {
    problem = "partitioned volumes are not supported";
  }
  else if (this->GetUseDepthPass() || this->GetRenderToImage())
  {
    problem = "the depth pass and render-to-image modes are not supported";
  }
  else if (vol->GetProperty() &&
    vol->GetProperty()->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    problem = "only 1D transfer functions are supported";
  }
  else if (vol->GetProperty() && vol->GetProperty()->HasGradientOpacity())
  {
    // vtkVolumeProperty::GetGradientOpacity and DeepCopy create a default
    // function where there was none: say how to remove it.
    problem = "gradient opacity is not supported (the volume property has a gradient opacity "
              "function, which vtkVolumeProperty::GetGradientOpacity and DeepCopy create; "
              "SetGradientOpacity(nullptr) removes it)";
  }
  if (problem.empty())
  {
    this->LastWarning.clear();
    return true;
  }
  if (problem != this->LastWarning)
  {
    vtkWarningMacro("Rendering without the peel: " << problem << ".");
    this->LastWarning = problem;
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::PreparePeel(vtkRenderer* ren, vtkVolume* vol)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window || !this->PreLoadData(ren, vol))
  {
    return false;
  }
  auto input = this->AssembledInputs.find(0);
  if (input == this->AssembledInputs.end() || !input->second.Texture)
  {
    return false;
  }
  vtkVolumeTexture* texture = input->second.Texture;
  vtkVolumeTexture::VolumeBlock* block = texture->GetCurrentBlock();
  if (!block)
  {
    return false;
  }
  // The proxy box is the volume's unless we enlarged it on an earlier
  // render (the ray caster rewrites it whenever it uploads the volume).
  if (!std::equal(block->VolumeGeometry, block->VolumeGeometry + 24, this->InstalledGeometry))
  {
    std::copy(block->VolumeGeometry, block->VolumeGeometry + 24, this->OriginalGeometry);
  }

  // Frames: texture coordinates (what the shader marches in) <-> data space.
  vtkNew<vtkMatrix4x4> pointToCell;
  vtkMatrix4x4::Invert(texture->CellToPointMatrix, pointToCell);
  vtkNew<vtkMatrix4x4> texToData;
  vtkMatrix4x4::Multiply4x4(block->TextureToDataset, pointToCell, texToData);
  vtkNew<vtkMatrix4x4> dataToTex;
  vtkMatrix4x4::Invert(texToData, dataToTex);

  // The peels of this render: oriented for the view, each left out (with an
  // error, said once) where it has no usable matrix, also in the shader's
  // float precision. Per peel: data <-> template space, and texture
  // coordinates <-> template space.
  const int count = this->Peels->GetNumberOfPeels();
  const bool several = count > 1;
  std::string problem;
  this->ActivePeels.clear();
  std::vector<float> texToTemplates, templateToTexs;
  for (int i = 0; i < count; ++i)
  {
    vtkPeel* peel = this->Peels->GetPeel(i);
    const std::string which = several ? "peel " + std::to_string(i) : std::string("its");
    if (!vtkPeelVolumeMapper::OrientPeel(peel, ren, vol))
    {
      problem += (several ? "Leaving out " + which + ": its"
                          : std::string("Rendering without the "
                                        "peel: its")) +
        " template matrix is not finite and invertible (check the normal, half extents and "
        "fixed matrix). ";
      continue;
    }
    vtkNew<vtkMatrix4x4> dataToTemplate;
    vtkMatrix4x4::Invert(peel->GetTemplateMatrix(), dataToTemplate);
    vtkNew<vtkMatrix4x4> texToTemplate;
    vtkMatrix4x4::Multiply4x4(dataToTemplate, texToData, texToTemplate);
    vtkNew<vtkMatrix4x4> templateToTex;
    vtkMatrix4x4::Multiply4x4(dataToTex, peel->GetTemplateMatrix(), templateToTex);
    // Matrices fine in double precision may not be in the shader's float.
    if (!FitsFloat(texToTemplate) || !FitsFloat(templateToTex))
    {
      problem += (several ? "Leaving out " + which + ": its"
                          : std::string("Rendering without the "
                                        "peel: its")) +
        " template matrix is too small or too large for the shader's float precision (template "
        "box half extents relative to the volume beyond 1e-30 or 1e30?). ";
      continue;
    }
    this->ActivePeels.push_back(peel);
    texToTemplates.resize(texToTemplates.size() + 16);
    StoreMatrix(texToTemplate, texToTemplates.data() + texToTemplates.size() - 16);
    templateToTexs.resize(templateToTexs.size() + 16);
    StoreMatrix(templateToTex, templateToTexs.data() + templateToTexs.size() - 16);
  }
  if (!problem.empty() && problem != this->PeelProblem)
  {
    problem.pop_back();
    vtkErrorMacro(<< problem);
    problem += " ";
  }
  this->PeelProblem = problem;
  const int active = static_cast<int>(this->ActivePeels.size());
  if (active == 0)
  {
    return false;
  }

  // The analytic mode has the rigid peel only: a curling peel needs its
  // template.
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

  vtkPeelShaderInjector::Configuration configuration;
  configuration.Analytic = analytic;
  configuration.SmoothRegions = this->SmoothRegions && !analytic;
  configuration.Shade = vol->GetProperty()->GetShade(0) != 0;
  configuration.SeparateTransferFunction =
    this->PeeledColor != nullptr || this->PeeledScalarOpacity != nullptr;
  configuration.Feature = this->UseFeature(window);
  configuration.PeelCount = active;
  configuration.Curl = curl;
  const double range[2] = { texture->ScalarRange[0][0], texture->ScalarRange[0][1] };
  if (configuration.SeparateTransferFunction)
  {
    vtkColorTransferFunction* color =
      this->PeeledColor ? this->PeeledColor : vol->GetProperty()->GetRGBTransferFunction(0);
    vtkPiecewiseFunction* opacity = this->PeeledScalarOpacity
      ? this->PeeledScalarOpacity
      : vol->GetProperty()->GetScalarOpacity(0);
    if (!this->Textures->UpdateTransferFunction(window, color, opacity, range))
    {
      return false;
    }
  }

  float rayBoxMin[3], rayBoxMax[3];
  this->UpdateProxyBox(texture, block, dataToTex, rayBoxMin, rayBoxMax);

  // The raw texture value that reads as the empty value after the ray
  // caster's scale and bias (which map the scalar range to [0, 1]).
  const double empty = std::isnan(this->EmptyValue) ? range[0] : this->EmptyValue;
  const double normalised = range[1] > range[0] ? (empty - range[0]) / (range[1] - range[0]) : 0.0;
  const float emptyRaw = static_cast<float>((normalised - texture->Bias[0]) / texture->Scale[0]);

  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  this->Injector->Install(shaderProperty, configuration);
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  uniforms->SetUniformMatrix4x4v("in_peelTexToTemplate", active, texToTemplates.data());
  uniforms->SetUniformMatrix4x4v("in_peelTemplateToTex", active, templateToTexs.data());
  uniforms->SetUniformf("in_peelEmptyRaw", emptyRaw);
  this->SetGradientUniforms(uniforms, configuration.Feature);
  uniforms->SetUniform3f("in_peelRayBoxMin", rayBoxMin);
  uniforms->SetUniform3f("in_peelRayBoxMax", rayBoxMax);

  // Activated textures keep their units until deactivated after the render.
  if (analytic || configuration.SmoothRegions)
  {
    std::vector<float> thesis;
    for (vtkPeel* peel : this->ActivePeels)
    {
      thesis.push_back(peel->GetThesisRegions() ? 1.f : 0.f);
    }
    uniforms->SetUniform1fv("in_peelThesisRegions", active, thesis.data());
  }
  if (curl)
  {
    std::vector<float> rigid;
    for (vtkPeel* peel : this->ActivePeels)
    {
      rigid.push_back(peel->IsRigid() ? 1.f : 0.f);
    }
    uniforms->SetUniform1fv("in_peelRigid", active, rigid.data());
  }
  if (!analytic)
  {
    std::vector<float> origins(3 * active), points(3 * active);
    for (int i = 0; i < active; ++i)
    {
      int origin[3], n[3];
      this->Textures->GetTemplatePlacement(i, origin, n);
      std::copy(origin, origin + 3, origins.begin() + 3 * i);
      std::copy(n, n + 3, points.begin() + 3 * i);
    }
    uniforms->SetUniform3fv(
      "in_peelTemplateOrigin", active, reinterpret_cast<const float(*)[3]>(origins.data()));
    uniforms->SetUniform3fv(
      "in_peelTemplatePoints", active, reinterpret_cast<const float(*)[3]>(points.data()));
    vtkTextureObject* templateTexture = this->Textures->GetTemplateTexture();
    templateTexture->Activate();
    uniforms->SetUniformi("in_peelTemplate", templateTexture->GetTextureUnit());
    this->TemplateActive = true;
  }
  if (configuration.SeparateTransferFunction)
  {
    vtkTextureObject* transfer = this->Textures->GetTransferFunctionTexture();
    transfer->Activate();
    uniforms->SetUniformi("in_peelTransferFunction", transfer->GetTextureUnit());
    uniforms->SetUniformf("in_peelOpacityUnitDistance",
      static_cast<float>(vol->GetProperty()->GetScalarOpacityUnitDistance(0)));
  }
  if (configuration.Feature)
  {
    // Volume texture coordinates -> the mask's point index -> the feature
    // texture's coordinates (point-centred texels: (i + 0.5) / n).
    vtkImageData* mask = this->FeatureField->GetMask();
    int dims[3];
    mask->GetDimensions(dims);
    vtkNew<vtkMatrix4x4> indexToTex;
    for (int axis = 0; axis < 3; ++axis)
    {
      indexToTex->SetElement(axis, axis, 1.0 / dims[axis]);
      indexToTex->SetElement(axis, 3, 0.5 / dims[axis]);
    }
    vtkNew<vtkMatrix4x4> dataToFeature;
    vtkMatrix4x4::Multiply4x4(indexToTex, mask->GetPhysicalToIndexMatrix(), dataToFeature);
    vtkNew<vtkMatrix4x4> texToFeature;
    vtkMatrix4x4::Multiply4x4(dataToFeature, texToData, texToFeature);
    SetMatrixUniform(uniforms, "in_peelTexToFeature", texToFeature);
    vtkTextureObject* feature = this->Textures->GetFeatureTexture();
    feature->Activate();
    uniforms->SetUniformi("in_peelFeature", feature->GetTextureUnit());
    this->FeatureActive = true;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeMapper::OrientPeel(vtkPeel* peel, vtkRenderer* ren, vtkProp3D* prop)
{
  if (!peel || !ren || !prop || !ren->GetActiveCamera())
  {
    return false;
  }
  double view[3];
  vtkPeelVolumeMapper::ComputeViewVector(ren, prop, peel->GetSurfacePoint(), view);
  // The camera's right (direction of projection x view up) in data space,
  // for ScreenAligned peels.
  vtkCamera* camera = ren->GetActiveCamera();
  const double* dop = camera->GetDirectionOfProjection();
  const double* up = camera->GetViewUp();
  const double right[4] = { dop[1] * up[2] - dop[2] * up[1], dop[2] * up[0] - dop[0] * up[2],
    dop[0] * up[1] - dop[1] * up[0], 0.0 };
  vtkNew<vtkMatrix4x4> worldToData;
  vtkMatrix4x4::Invert(prop->GetMatrix(), worldToData);
  double rightData[4];
  worldToData->MultiplyPoint(right, rightData);
  return peel->UpdateTemplateMatrix(view, rightData);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::ComputeViewVector(
  vtkRenderer* ren, vtkProp3D* prop, const double surfacePoint[3], double view[3])
{
  // From the surface point to the eye in data space, or minus the direction
  // of projection for a parallel camera (or an eye on the surface point).
  vtkCamera* camera = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> worldToData;
  vtkMatrix4x4::Invert(prop->GetMatrix(), worldToData);
  const double* dop = camera->GetDirectionOfProjection();
  const double dir[4] = { -dop[0], -dop[1], -dop[2], 0.0 };
  double dirData[4];
  worldToData->MultiplyPoint(dir, dirData);
  const double* position = camera->GetPosition();
  const double eye[4] = { position[0], position[1], position[2], 1.0 };
  double eyeData[4];
  worldToData->MultiplyPoint(eye, eyeData);
  const double* p0 = surfacePoint;
  double toEye[3] = { eyeData[0] / eyeData[3] - p0[0], eyeData[1] / eyeData[3] - p0[1],
    eyeData[2] / eyeData[3] - p0[2] };
  const double length = std::sqrt(toEye[0] * toEye[0] + toEye[1] * toEye[1] + toEye[2] * toEye[2]);
  const double dirLength =
    std::sqrt(dirData[0] * dirData[0] + dirData[1] * dirData[1] + dirData[2] * dirData[2]);
  const bool useDirection = camera->GetParallelProjection() || !(length > 0.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    view[axis] = useDirection ? dirData[axis] / dirLength : toEye[axis] / length;
  }
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::UpdateProxyBox(vtkVolumeTexture* texture,
  vtkVolumeTexture::VolumeBlock* block, vtkMatrix4x4* dataToTex, float rayBoxMin[3],
  float rayBoxMax[3])
{
  // The proxy box: union of the volume's box and the parts of the templates'
  // that the flaps can carry material into, each peel's from what the peels
  // below it show (a template box far larger than the volume must not make
  // rays march through all of it). The ray box is the same box in texture
  // coordinates.
  double unionBounds[6];
  CornerBounds(this->OriginalGeometry, unionBounds);
  for (vtkPeel* peel : this->ActivePeels)
  {
    double below[6];
    std::copy(unionBounds, unionBounds + 6, below);
    peel->GetPeeledBounds(below, unionBounds);
  }
  double corners[24];
  BoxCorners(unionBounds, corners);
  if (!std::equal(corners, corners + 24, block->VolumeGeometry))
  {
    std::copy(corners, corners + 24, block->VolumeGeometry);
    // Tells the ray caster to rebuild its proxy polydata from the geometry.
    texture->UploadTime.Modified();
  }
  std::copy(corners, corners + 24, this->InstalledGeometry);
  std::fill(rayBoxMin, rayBoxMin + 3, VTK_FLOAT_MAX);
  std::fill(rayBoxMax, rayBoxMax + 3, -VTK_FLOAT_MAX);
  for (int i = 0; i < 8; ++i)
  {
    const double p[4] = { corners[3 * i], corners[3 * i + 1], corners[3 * i + 2], 1.0 };
    double t[4];
    dataToTex->MultiplyPoint(p, t);
    for (int axis = 0; axis < 3; ++axis)
    {
      rayBoxMin[axis] = std::min(rayBoxMin[axis], static_cast<float>(t[axis]));
      rayBoxMax[axis] = std::max(rayBoxMax[axis], static_cast<float>(t[axis]));
    }
  }
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::SetGradientUniforms(vtkUniforms* uniforms, bool feature)
{
  // Per peel k: how far (template units, max norm) the gradient's fetches
  // reach: one voxel along each axis, carried to the peel through the peels
  // above it (applied first; each may have displaced the point, so every
  // subset of their motions is bounded), plus, with the binary template,
  // half a template texel so that the nearest-point region of every
  // neighbour equals the exact one; times sqrt(2) because the regions also
  // test the source s = R^-1 u, and the rotation about the hinge can stretch
  // a max-norm offset by that much. Smooth and analytic regions are decided
  // at the sample itself, so their reach, and with it the band where the
  // full rule's differences replace the fast gradient, does not depend on
  // the template's resolution: for a rigid peel the interpolated
  // displacement is exact, and smooth regions give the analytic image at
  // any resolution. Template work is done where the fetches can reach a box.
  using Matrix3 = std::array<std::array<double, 3>, 3>;
  auto multiply = [](const Matrix3& a, const Matrix3& b)
  {
    Matrix3 m{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        for (int i = 0; i < 3; ++i)
        {
          m[r][c] += a[r][i] * b[i][c];
        }
      }
    }
    return m;
  };
  auto linear = [](vtkMatrix4x4* m)
  {
    Matrix3 a{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[r][c] = m->GetElement(r, c);
      }
    }
    return a;
  };
  double spacing[3];
  vtkImageData::SafeDownCast(this->GetInput())->GetSpacing(spacing);
  const int count = static_cast<int>(this->ActivePeels.size());

  // The source map's Jacobian of each peel in data space, J = M R^-1 M^-1
  // (3x3 parts; the ray caster's gradients live in data space), and R^-1.
  std::vector<Matrix3> jacobians(count), inverses(count), dataToTemplates(count);
  for (int k = 0; k < count; ++k)
  {
    vtkPeel* peel = this->ActivePeels[k];
    const auto angle = vtkPeelMath::AngleFromDegrees<double>(peel->GetAngle());
    inverses[k] = Matrix3{ { { angle.Cos, 0.0, angle.Sin }, { 0.0, 1.0, 0.0 },
      { -angle.Sin, 0.0, angle.Cos } } };
    vtkNew<vtkMatrix4x4> dataToTemplate;
    vtkMatrix4x4::Invert(peel->GetTemplateMatrix(), dataToTemplate);
    dataToTemplates[k] = linear(dataToTemplate);
    // (A curling peel's source map is not linear: its samples never take
    // the fast gradient, so its Jacobian is not needed; the identity.)
    jacobians[k] = peel->IsRigid()
      ? multiply(multiply(linear(peel->GetTemplateMatrix()), inverses[k]), dataToTemplates[k])
      : Matrix3{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  }

  std::vector<float> reaches(count), featureReaches(2 * count);
  std::vector<float> rotations(16 * count), transforms(16 * count);
  for (int k = 0; k < count; ++k)
  {
    // Every subset of the motions of the peels above k (k+1 .. count-1):
    // the offsets at peel k are P d with P their product in order.
    const int above = count - 1 - k;
    double voxel = 0.0, here = 0.0, there = 0.0;
    for (int subset = 0; subset < (1 << above); ++subset)
    {
      Matrix3 product{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
      for (int j = k + 1; j < count; ++j)
      {
        if (subset & (1 << (j - k - 1)))
        {
          product = multiply(product, jacobians[j]);
        }
      }
      const Matrix3 toTemplate = multiply(dataToTemplates[k], product);
      const Matrix3 toSource = multiply(jacobians[k], product);
      for (int axis = 0; axis < 3; ++axis)
      {
        double l1Here = 0.0, l1There = 0.0;
        for (int r = 0; r < 3; ++r)
        {
          voxel = std::max(voxel, std::abs(toTemplate[r][axis] * spacing[axis]));
          // The feature's distance in voxels changes by at most the L1
          // norm of the step in voxels.
          l1Here += std::abs(product[r][axis] * spacing[axis] / spacing[r]);
          l1There += std::abs(toSource[r][axis] * spacing[axis] / spacing[r]);
        }
        here = std::max(here, l1Here);
        there = std::max(there, l1There);
      }
    }
    const int* res = this->ActivePeels[k]->GetTemplateResolution();
    double texel = 0.0;
    for (int axis = 0; this->SamplingMode == Template && !this->SmoothRegions && axis < 3; ++axis)
    {
      texel = std::max(texel, 2.0 / (res[axis] - 1));
    }
    const double reach = std::sqrt(2.0) * (voxel + 0.5 * texel) + 1e-4;
    reaches[k] = static_cast<float>(std::min(reach, 1e6));
    // Beyond these (plus the 8-bit filtering's rounding) the neighbours lie
    // on the sample's side of the feature's surface, at the point and at its
    // source, and the fast gradient holds.
    featureReaches[2 * k] = static_cast<float>(std::min(here + 0.05, 1e6));
    featureReaches[2 * k + 1] = static_cast<float>(std::min(there + 0.05, 1e6));
    // GLSL receives R^-1 and J^T (the transform of a gradient through the
    // source map).
    double rotation[4][4] = {}, transform[4][4] = {};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        rotation[r][c] = inverses[k][r][c];
        transform[r][c] = jacobians[k][c][r];
      }
    }
    rotation[3][3] = transform[3][3] = 1.0;
    StoreMatrix(rotation, rotations.data() + 16 * k);
    StoreMatrix(transform, transforms.data() + 16 * k);
  }
  uniforms->SetUniform1fv("in_peelGradientReach", count, reaches.data());
  uniforms->SetUniformMatrix4x4v("in_peelInverseRotation", count, rotations.data());
  uniforms->SetUniformMatrix4x4v("in_peelGradientTransform", count, transforms.data());
  if (feature)
  {
    uniforms->SetUniform2fv(
      "in_peelFeatureReach", count, reinterpret_cast<const float(*)[2]>(featureReaches.data()));
  }
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  // Scalars with fewer values than the image has points (or cells) would be
  // read past their end, by the stock ray caster too: draw nothing.
  vtkDataSet* input = this->GetInput();
  int cellFlag = 0;
  vtkDataArray* scalars = input ? vtkAbstractMapper::GetScalars(input, this->ScalarMode,
                                    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag)
                                : nullptr;
  const vtkIdType expected =
    input ? (cellFlag ? input->GetNumberOfCells() : input->GetNumberOfPoints()) : 0;
  if (scalars && scalars->GetNumberOfTuples() != expected)
  {
    if (this->LastWarning != "scalar count")
    {
      vtkErrorMacro("The input's scalars have " << scalars->GetNumberOfTuples() << " values for "
                                                << expected << (cellFlag ? " cells" : " points")
                                                << "; nothing is drawn.");
      this->LastWarning = "scalar count";
    }
    return;
  }
  if (this->LastWarning == "scalar count")
  {
    this->LastWarning.clear();
  }

  const bool peel = this->Peels->GetNumberOfPeels() > 0 && this->PeelEnabled &&
    this->CanPeel(vol) && this->PreparePeel(ren, vol);
  if (!peel && this->Injector->IsInstalled())
  {
    // Back to the stock shader and the volume's own proxy box.
    this->Injector->Remove();
    auto input = this->AssembledInputs.find(0);
    if (input != this->AssembledInputs.end() && input->second.Texture)
    {
      vtkVolumeTexture::VolumeBlock* block = input->second.Texture->GetCurrentBlock();
      if (block &&
        std::equal(block->VolumeGeometry, block->VolumeGeometry + 24, this->InstalledGeometry))
      {
        std::copy(this->OriginalGeometry, this->OriginalGeometry + 24, block->VolumeGeometry);
        input->second.Texture->UploadTime.Modified();
      }
    }
  }

  this->ShaderUpdated = false;
  this->Superclass::GPURender(ren, vol);
  if (!this->ShaderUpdated)
  {
    ++this->NumberOfShaderBuilds;
  }

  if (this->TemplateActive)
  {
    this->Textures->GetTemplateTexture()->Deactivate();
    this->TemplateActive = false;
  }
  if (this->FeatureActive)
  {
    this->Textures->GetFeatureTexture()->Deactivate();
    this->FeatureActive = false;
  }
  if (peel)
  {
    if (this->Textures->GetTransferFunctionTexture() &&
      (this->PeeledColor || this->PeeledScalarOpacity))
    {
      this->Textures->GetTransferFunctionTexture()->Deactivate();
    }
  }
}

//------------------------------------------------------------------------------
void vtkPeelVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Textures->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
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
