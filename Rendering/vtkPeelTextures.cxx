#include "vtkPeelTextures.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <vector>

// A factory may override it (tests do, to play an OpenGL without float 3D
// textures).
vtkObjectFactoryNewMacro(vtkPeelTextures);

namespace
{
// Entries of the peel transfer function table (the ray caster's own tables
// use up to 1024 too).
constexpr int TableSize = 1024;

vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* window)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  return texture;
}
}

//------------------------------------------------------------------------------
vtkPeelTextures::vtkPeelTextures() = default;

//------------------------------------------------------------------------------
vtkPeelTextures::~vtkPeelTextures() = default;

//------------------------------------------------------------------------------
bool vtkPeelTextures::UpdateTemplate(vtkOpenGLRenderWindow* window, vtkImageData* peelTemplate)
{
  auto* values = peelTemplate
    ? vtkFloatArray::SafeDownCast(peelTemplate->GetPointData()->GetScalars())
    : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (peelTemplate)
  {
    peelTemplate->GetDimensions(dims);
  }
  if (!values || values->GetNumberOfComponents() != 4 || dims[0] < 2 || dims[1] < 2 ||
    dims[2] < 2 ||
    values->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2])
  {
    if (peelTemplate && this->RefusedTemplate == peelTemplate &&
      this->RefusedTemplateTime >= peelTemplate->GetMTime())
    {
      return false; // said so already
    }
    this->RefusedTemplate = peelTemplate;
    this->RefusedTemplateTime = peelTemplate ? peelTemplate->GetMTime() : 0;
    vtkErrorMacro("The peel template must be a grid of at least 2x2x2 points with 4-component "
                  "float scalars (displacement, region).");
    return false;
  }
  if (this->Template && this->Template->GetContext() != window)
  {
    this->Template->ReleaseGraphicsResources(this->Template->GetContext());
    this->Template = nullptr;
  }
  if (this->Template && this->UploadedTemplate == peelTemplate &&
    this->UploadedTemplateTime >= peelTemplate->GetMTime())
  {
    return true;
  }
  // Refuse what would not upload whole: more texels per axis than the GL
  // allows, or more than 1 GiB (RGBA32F 512^3 is 2 GiB; rasterisers such as
  // llvmpipe address textures with 32-bit offsets and read such a texture
  // wrongly, with no GL error).
  const int maxSize = vtkTextureObject::GetMaximumTextureSize3D(window);
  const double mebibytes = 16.0 * dims[0] * dims[1] * dims[2] / (1024.0 * 1024.0);
  if ((maxSize > 0 && std::max({ dims[0], dims[1], dims[2] }) > maxSize) || mebibytes > 1024.0)
  {
    if (this->RefusedTemplate == peelTemplate &&
      this->RefusedTemplateTime >= peelTemplate->GetMTime())
    {
      return false; // said so already
    }
    this->RefusedTemplate = peelTemplate;
    this->RefusedTemplateTime = peelTemplate->GetMTime();
    vtkErrorMacro("The peel template of "
      << dims[0] << "x" << dims[1] << "x" << dims[2] << " (" << mebibytes
      << " MiB of RGBA32F) is larger than the GPU texture limits (" << maxSize
      << " texels per axis, 1024 MiB); use a template resolution of 256 or less.");
    return false;
  }
  if (this->FailedWindow == window)
  {
    return false; // this context cannot hold the template: said so already
  }
  if (!this->Template)
  {
    this->Template = MakeTexture(window);
  }
  if (!this->CreateTemplateTexture(this->Template, dims, values->GetPointer(0)))
  {
    vtkErrorMacro("Could not create the 3D float texture for the peel template ("
      << dims[0] << "x" << dims[1] << "x" << dims[2]
      << "); this OpenGL lacks float 3D textures? The peel is left out in this window.");
    this->Template = nullptr;
    this->FailedWindow = window;
    return false;
  }
  this->UploadedTemplate = peelTemplate;
  this->UploadedTemplateTime = peelTemplate->GetMTime();
  ++this->NumberOfTemplateUploads;
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelTextures::CreateTemplateTexture(
  vtkTextureObject* texture, const int dims[3], float* values)
{
  return texture->Create3DFromRaw(dims[0], dims[1], dims[2], 4, VTK_FLOAT, values);
}

//------------------------------------------------------------------------------
bool vtkPeelTextures::UpdateFeature(vtkOpenGLRenderWindow* window, vtkImageData* field)
{
  auto* values =
    field ? vtkUnsignedCharArray::SafeDownCast(field->GetPointData()->GetScalars()) : nullptr;
  if (!values || values->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The feature field must have unsigned char point scalars.");
    return false;
  }
  if (this->Feature && this->Feature->GetContext() != window)
  {
    this->Feature->ReleaseGraphicsResources(this->Feature->GetContext());
    this->Feature = nullptr;
  }
  if (this->Feature && this->UploadedFeature == field &&
    this->UploadedFeatureTime >= field->GetMTime())
  {
    return true;
  }
  int dims[3];
  field->GetDimensions(dims);
  if (!this->Feature)
  {
    this->Feature = MakeTexture(window);
  }
  if (!this->Feature->Create3DFromRaw(
        dims[0], dims[1], dims[2], 1, VTK_UNSIGNED_CHAR, values->GetPointer(0)))
  {
    vtkErrorMacro("Could not create the 3D texture of the feature mask ("
      << dims[0] << "x" << dims[1] << "x" << dims[2] << ").");
    this->Feature = nullptr;
    return false;
  }
  this->UploadedFeature = field;
  this->UploadedFeatureTime = field->GetMTime();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelTextures::UpdateTransferFunction(vtkOpenGLRenderWindow* window,
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, const double range[2])
{
  if (!color || !opacity)
  {
    return false;
  }
  if (this->TransferFunction && this->TransferFunction->GetContext() != window)
  {
    this->TransferFunction->ReleaseGraphicsResources(this->TransferFunction->GetContext());
    this->TransferFunction = nullptr;
  }
  const vtkMTimeType time = std::max(color->GetMTime(), opacity->GetMTime());
  if (this->TransferFunction && time <= this->UploadedTransferTime &&
    range[0] == this->UploadedRange[0] && range[1] == this->UploadedRange[1])
  {
    return true;
  }
  std::vector<float> table(4 * TableSize);
  for (int i = 0; i < TableSize; ++i)
  {
    const double v = range[0] + (range[1] - range[0]) * i / (TableSize - 1);
    double rgb[3];
    color->GetColor(v, rgb);
    table[4 * i + 0] = static_cast<float>(rgb[0]);
    table[4 * i + 1] = static_cast<float>(rgb[1]);
    table[4 * i + 2] = static_cast<float>(rgb[2]);
    table[4 * i + 3] = static_cast<float>(opacity->GetValue(v));
  }
  if (!this->TransferFunction)
  {
    this->TransferFunction = MakeTexture(window);
  }
  if (!this->TransferFunction->Create2DFromRaw(TableSize, 1, 4, VTK_FLOAT, table.data()))
  {
    vtkErrorMacro("Could not create the peel transfer function texture.");
    this->TransferFunction = nullptr;
    return false;
  }
  this->UploadedTransferTime = time;
  this->UploadedRange[0] = range[0];
  this->UploadedRange[1] = range[1];
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Template)
  {
    this->Template->ReleaseGraphicsResources(window);
    this->Template = nullptr;
  }
  if (this->TransferFunction)
  {
    this->TransferFunction->ReleaseGraphicsResources(window);
    this->TransferFunction = nullptr;
  }
  if (this->Feature)
  {
    this->Feature->ReleaseGraphicsResources(window);
    this->Feature = nullptr;
  }
  this->UploadedFeature = nullptr;
  this->UploadedFeatureTime = 0;
  this->UploadedTemplate = nullptr;
  this->UploadedTemplateTime = 0;
  if (this->FailedWindow == window)
  {
    this->FailedWindow = nullptr; // a new context may do better
  }
  this->UploadedTransferTime = 0;
}

//------------------------------------------------------------------------------
void vtkPeelTextures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Template: " << this->Template.Get() << "\n";
  os << indent << "TransferFunction: " << this->TransferFunction.Get() << "\n";
  os << indent << "Feature: " << this->Feature.Get() << "\n";
  os << indent << "NumberOfTemplateUploads: " << this->NumberOfTemplateUploads << "\n";
}
