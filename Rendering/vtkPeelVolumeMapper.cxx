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
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkPeelVolumeMapper);
vtkCxxSetObjectMacro(vtkPeelVolumeMapper, Peel, vtkPeel);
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
  : Peel(nullptr)
  , PeelEnabled(true)
  , PeeledColor(nullptr)
  , PeeledScalarOpacity(nullptr)
  , EmptyValue(std::nan(""))
  , SamplingMode(Template)
  , SmoothRegions(true)
  , Alignment(Axis)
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
}

//------------------------------------------------------------------------------
vtkPeelVolumeMapper::~vtkPeelVolumeMapper()
{
  this->SetPeel(nullptr);
  this->SetPeeledColor(nullptr);
  this->SetPeeledScalarOpacity(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkPeelVolumeMapper::GetSamplingModeAsString()
{
  return this->SamplingMode == Analytic ? "Analytic" : "Template";
}

//------------------------------------------------------------------------------
const char* vtkPeelVolumeMapper::GetAlignmentAsString()
{
  return this->Alignment == Feature ? "Feature" : "Axis";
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
  if (this->Alignment != Feature)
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
  if (!this->Peel || !this->PeelEnabled || !bounds)
  {
    return bounds;
  }
  std::copy(bounds, bounds + 6, this->PeelBounds);
  double box[6];
  if (this->Peel->GetOrientationMode() == vtkPeel::Fixed)
  {
    this->Peel->GetPeeledBounds(bounds, box);
  }
  else
  {
    // The view-dependent box turns about the normal as the camera moves:
    // bound it by the sphere around its centre that holds every turn. The
    // flap moves material about the hinge through the centre, stretching
    // distances from it by at most the box's aspect ratio: a box far larger
    // than the volume shows nothing beyond that.
    // A screen-aligned box's centre turns about the surface point too.
    const double* p = this->Peel->GetSurfacePoint();
    const double* n = this->Peel->GetNormal();
    const double* s = this->Peel->GetHalfExtents();
    const bool screen = this->Peel->GetOrientationMode() == vtkPeel::ScreenAligned;
    const double d = screen ? 0.0 : this->Peel->GetDepth();
    double radius = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) +
      (screen ? std::abs(this->Peel->GetDepth()) : 0.0);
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
      this->PeelBounds[2 * axis] = std::min(this->PeelBounds[2 * axis], box[2 * axis]);
      this->PeelBounds[2 * axis + 1] = std::max(this->PeelBounds[2 * axis + 1], box[2 * axis + 1]);
    }
  }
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
    // PreparePeel's errors are cleared when it succeeds.
    if (this->LastWarning != "matrix" && this->LastWarning != "float")
    {
      this->LastWarning.clear();
    }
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

  if (!vtkPeelVolumeMapper::OrientPeel(this->Peel, ren, vol))
  {
    if (this->LastWarning != "matrix")
    {
      vtkErrorMacro("Rendering without the peel: its template matrix is not finite and "
                    "invertible (check the normal, half extents and fixed matrix).");
      this->LastWarning = "matrix";
    }
    return false;
  }
  const bool analytic = this->SamplingMode == Analytic;
  if (!analytic && !this->Textures->UpdateTemplate(window, this->Peel->GetTemplate()))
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

  // Frames: texture coordinates (what the shader marches in) <-> data space
  // <-> template space.
  vtkNew<vtkMatrix4x4> pointToCell;
  vtkMatrix4x4::Invert(texture->CellToPointMatrix, pointToCell);
  vtkNew<vtkMatrix4x4> texToData;
  vtkMatrix4x4::Multiply4x4(block->TextureToDataset, pointToCell, texToData);
  vtkNew<vtkMatrix4x4> dataToTex;
  vtkMatrix4x4::Invert(texToData, dataToTex);
  vtkMatrix4x4* templateToData = this->Peel->GetTemplateMatrix();
  vtkNew<vtkMatrix4x4> dataToTemplate;
  vtkMatrix4x4::Invert(templateToData, dataToTemplate);
  vtkNew<vtkMatrix4x4> texToTemplate;
  vtkMatrix4x4::Multiply4x4(dataToTemplate, texToData, texToTemplate);
  vtkNew<vtkMatrix4x4> templateToTex;
  vtkMatrix4x4::Multiply4x4(dataToTex, templateToData, templateToTex);

  // Matrices fine in double precision may not be in the shader's float.
  for (vtkMatrix4x4* m : { texToTemplate.Get(), templateToTex.Get() })
  {
    if (!FitsFloat(m))
    {
      if (this->LastWarning != "float")
      {
        vtkErrorMacro("Rendering without the peel: its template matrix is too small or too "
                      "large for the shader's float precision (template box half extents "
                      "relative to the volume beyond 1e-30 or 1e30?).");
        this->LastWarning = "float";
      }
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
  SetMatrixUniform(uniforms, "in_peelTexToTemplate", texToTemplate);
  SetMatrixUniform(uniforms, "in_peelTemplateToTex", templateToTex);
  uniforms->SetUniformf("in_peelEmptyRaw", emptyRaw);
  this->SetGradientUniforms(uniforms, dataToTemplate, configuration.Feature);
  uniforms->SetUniform3f("in_peelRayBoxMin", rayBoxMin);
  uniforms->SetUniform3f("in_peelRayBoxMax", rayBoxMax);

  // Activated textures keep their units until deactivated after the render.
  if (analytic || configuration.SmoothRegions)
  {
    uniforms->SetUniformf("in_peelThesisRegions", this->Peel->GetThesisRegions() ? 1.f : 0.f);
  }
  if (!analytic)
  {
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
  if (this->LastWarning == "matrix" || this->LastWarning == "float")
  {
    this->LastWarning.clear();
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
  // The proxy box: union of the volume's box and the part of the template's
  // that the flap can carry material into (a template box far larger than
  // the volume must not make rays march through all of it). The ray box is
  // the same box in texture coordinates.
  double volumeBounds[6], unionBounds[6];
  CornerBounds(this->OriginalGeometry, volumeBounds);
  this->Peel->GetPeeledBounds(volumeBounds, unionBounds);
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
void vtkPeelVolumeMapper::SetGradientUniforms(
  vtkUniforms* uniforms, vtkMatrix4x4* dataToTemplate, bool feature)
{
  // How far (template units, max norm) the gradient's fetches reach: one
  // voxel along each axis, plus, with the binary template, half a template
  // texel so that the nearest-point region of every neighbour equals the
  // exact one; times sqrt(2) because the regions also test the source
  // s = R^-1 u, and the rotation about the hinge can stretch a max-norm
  // offset by that much. Smooth and analytic regions are decided at the
  // sample itself, so their reach, and with it the band where the full
  // rule's differences replace the fast gradient, does not depend on the
  // template's resolution: for a rigid peel the interpolated displacement
  // is exact, and smooth regions give the analytic image at any resolution.
  double spacing[3];
  vtkImageData::SafeDownCast(this->GetInput())->GetSpacing(spacing);
  double voxel = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int r = 0; r < 3; ++r)
    {
      voxel = std::max(voxel, std::abs(dataToTemplate->GetElement(r, axis) * spacing[axis]));
    }
  }
  const int* res = this->Peel->GetTemplateResolution();
  double texel = 0.0;
  for (int axis = 0; this->SamplingMode == Template && !this->SmoothRegions && axis < 3; ++axis)
  {
    texel = std::max(texel, 2.0 / (res[axis] - 1));
  }
  const double reach = std::sqrt(2.0) * (voxel + 0.5 * texel) + 1e-4;
  uniforms->SetUniformf("in_peelGradientReach", static_cast<float>(std::min(reach, 1e6)));
  // Template work is done where the gradient's fetches can reach the box.
  uniforms->SetUniformf("in_peelNearMargin", static_cast<float>(std::min(reach, 1e6)));

  // R^-1 in template space, and the transform of the flap's gradients:
  // J^T with J = M R^-1 M^-1 (3x3 parts) the source map's Jacobian in data
  // space, where the ray caster's gradients live.
  const auto angle = vtkPeelMath::AngleFromDegrees<double>(this->Peel->GetAngle());
  const double inverse[3][3] = { { angle.Cos, 0.0, angle.Sin }, { 0.0, 1.0, 0.0 },
    { -angle.Sin, 0.0, angle.Cos } };
  vtkMatrix4x4* templateToData = this->Peel->GetTemplateMatrix();
  double jacobian[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double sum = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          sum +=
            templateToData->GetElement(r, i) * inverse[i][j] * dataToTemplate->GetElement(j, c);
        }
      }
      jacobian[r][c] = sum;
    }
  }
  // Custom matrices reach GLSL transposed: store R^-1 transposed, and J as
  // it is (GLSL then holds J^T).
  float rotation[9], transform[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      rotation[3 * c + r] = static_cast<float>(inverse[r][c]);
      transform[3 * r + c] = static_cast<float>(jacobian[r][c]);
    }
  }
  uniforms->SetUniformMatrix3x3("in_peelInverseRotation", rotation);
  uniforms->SetUniformMatrix3x3("in_peelGradientTransform", transform);

  if (feature)
  {
    // How far the feature's signed distance (voxels; it changes by at most
    // one per voxel step along an axis) can change between a sample and the
    // gradient's neighbours: one voxel at the sample; at its source, the L1
    // norm (in voxels) of a voxel step carried through the source map.
    // Beyond these (plus the 8-bit filtering's rounding) the neighbours lie
    // on the sample's side of the feature's surface and the fast gradient
    // holds.
    double source = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      double l1 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        l1 += std::abs(jacobian[k][i] * spacing[i] / spacing[k]);
      }
      source = std::max(source, l1);
    }
    const float reach[2] = { 1.05f, static_cast<float>(std::min(source + 0.05, 1e6)) };
    uniforms->SetUniform2f("in_peelFeatureReach", reach);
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

  const bool peel =
    this->Peel && this->PeelEnabled && this->CanPeel(vol) && this->PreparePeel(ren, vol);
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
  os << indent << "Peel: " << this->Peel << "\n";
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
