#include "vtkPeelTextures.h"

#include "vtkColorTransferFunction.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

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
bool vtkPeelTextures::UpdateTemplates(
  vtkOpenGLRenderWindow* window, const std::vector<vtkImageData*>& templates)
{
  // Said once per template until it changes.
  auto refuse = [this](vtkImageData* t)
  {
    auto it = this->RefusedTemplates.find(t);
    const bool said = it != this->RefusedTemplates.end() && t && it->second >= t->GetMTime();
    this->RefusedTemplates[t] = t ? t->GetMTime() : 0;
    return !said;
  };
  std::vector<int> dims(3 * templates.size(), 0);
  std::vector<float*> values(templates.size(), nullptr);
  int stack[3] = { 0, 0, 0 }; // the texture: widest, highest, all depths
  for (std::size_t i = 0; i < templates.size(); ++i)
  {
    vtkImageData* t = templates[i];
    auto* array = t ? vtkFloatArray::SafeDownCast(t->GetPointData()->GetScalars()) : nullptr;
    int* d = &dims[3 * i];
    if (t)
    {
      t->GetDimensions(d);
    }
    if (!array || array->GetNumberOfComponents() != 4 || d[0] < 2 || d[1] < 2 || d[2] < 2 ||
      array->GetNumberOfTuples() != static_cast<vtkIdType>(d[0]) * d[1] * d[2])
    {
      if (refuse(t))
      {
        vtkErrorMacro("The peel template must be a grid of at least 2x2x2 points with "
                      "4-component float scalars (displacement, region).");
      }
      return false;
    }
    values[i] = array->GetPointer(0);
    stack[0] = std::max(stack[0], d[0]);
    stack[1] = std::max(stack[1], d[1]);
    stack[2] += d[2];
  }
  if (this->Template && this->Template->GetContext() != window)
  {
    this->Template->ReleaseGraphicsResources(this->Template->GetContext());
    this->Template = nullptr;
  }
  // Which templates changed; whether the stack is laid out as before.
  const bool sameLayout = this->Template && this->UploadedDimensions == dims;
  std::vector<bool> changed(templates.size(), true);
  bool any = !sameLayout;
  for (std::size_t i = 0; sameLayout && i < templates.size(); ++i)
  {
    changed[i] = this->UploadedTemplates[i] != templates[i] ||
      this->UploadedTemplateTimes[i] < templates[i]->GetMTime();
    any = any || changed[i];
  }
  if (!any)
  {
    return true;
  }
  // Refuse what would not upload whole: more texels per axis than the GL
  // allows, or more than 1 GiB (RGBA32F 512^3 is 2 GiB; rasterisers such as
  // llvmpipe address textures with 32-bit offsets and read such a texture
  // wrongly, with no GL error).
  const int maxSize = vtkTextureObject::GetMaximumTextureSize3D(window);
  const double mebibytes = 16.0 * stack[0] * stack[1] * stack[2] / (1024.0 * 1024.0);
  if ((maxSize > 0 && std::max({ stack[0], stack[1], stack[2] }) > maxSize) || mebibytes > 1024.0)
  {
    if (refuse(templates[0]))
    {
      vtkErrorMacro("The peel template"
        << (templates.size() > 1 ? "s, stacked, make " : " of ") << stack[0] << "x" << stack[1]
        << "x" << stack[2] << " (" << mebibytes << " MiB of RGBA32F), larger than the GPU "
        << "texture limits (" << maxSize << " texels per axis, 1024 MiB); use a template "
        << "resolution of 256 or less" << (templates.size() > 1 ? ", or fewer peels." : "."));
    }
    return false;
  }
  if (this->FailedWindow == window)
  {
    return false; // this context cannot hold the template: said so already
  }
  if (!sameLayout)
  {
    // A new texture: one template as it is, several stacked (the texels
    // between them are never read).
    std::vector<float> stacked;
    float* upload = values[0];
    if (templates.size() > 1)
    {
      stacked.assign(4 * static_cast<std::size_t>(stack[0]) * stack[1] * stack[2], 0.f);
      int z0 = 0;
      for (std::size_t i = 0; i < templates.size(); ++i)
      {
        const int* d = &dims[3 * i];
        for (int z = 0; z < d[2]; ++z)
        {
          for (int y = 0; y < d[1]; ++y)
          {
            const float* from = values[i] + 4 * (static_cast<std::size_t>(z) * d[1] + y) * d[0];
            float* to =
              stacked.data() + 4 * ((static_cast<std::size_t>(z0 + z) * stack[1] + y) * stack[0]);
            std::copy(from, from + 4 * d[0], to);
          }
        }
        z0 += d[2];
      }
      upload = stacked.data();
    }
    if (!this->Template)
    {
      this->Template = MakeTexture(window);
    }
    if (!this->CreateTemplateTexture(this->Template, stack, upload))
    {
      vtkErrorMacro("Could not create the 3D float texture for the peel template ("
        << stack[0] << "x" << stack[1] << "x" << stack[2]
        << "); this OpenGL lacks float 3D textures? The peel is left out in this window.");
      this->Template = nullptr;
      this->FailedWindow = window;
      return false;
    }
  }
  else
  {
    // The same layout: only the changed templates, in their own blocks.
    this->Template->Activate();
    int z0 = 0;
    for (std::size_t i = 0; i < templates.size(); ++i)
    {
      const int* d = &dims[3 * i];
      if (changed[i])
      {
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z0, d[0], d[1], d[2], GL_RGBA, GL_FLOAT, values[i]);
      }
      z0 += d[2];
    }
    this->Template->Deactivate();
  }
  for (std::size_t i = 0; i < templates.size(); ++i)
  {
    this->NumberOfTemplateUploads += changed[i] ? 1 : 0;
    this->RefusedTemplates.erase(templates[i]);
  }
  this->UploadedTemplates = templates;
  this->UploadedTemplateTimes.resize(templates.size());
  for (std::size_t i = 0; i < templates.size(); ++i)
  {
    this->UploadedTemplateTimes[i] = templates[i]->GetMTime();
  }
  this->UploadedDimensions = dims;
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelTextures::GetTemplatePlacement(int i, int origin[3], int points[3])
{
  origin[0] = origin[1] = origin[2] = 0;
  points[0] = points[1] = points[2] = 2;
  const int count = static_cast<int>(this->UploadedDimensions.size() / 3);
  for (int j = 0; j < count && j <= i; ++j)
  {
    const int* d = &this->UploadedDimensions[3 * j];
    if (j == i)
    {
      std::copy(d, d + 3, points);
    }
    else
    {
      origin[2] += d[2];
    }
  }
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
bool vtkPeelTextures::UpdateVisibility(
  vtkOpenGLRenderWindow* window, vtkImageData* table, bool linear)
{
  const std::string problem = vtkPeelTransferFunction2D::Check(table);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot peel under this 2D transfer function: " << problem << ".");
    return false;
  }
  if (this->Visibility && this->Visibility->GetContext() != window)
  {
    this->Visibility->ReleaseGraphicsResources(this->Visibility->GetContext());
    this->Visibility = nullptr;
  }
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  if (this->Visibility && table == this->UploadedVisibility &&
    table->GetMTime() <= this->UploadedVisibilityTime &&
    this->Visibility->GetMagnificationFilter() == filter)
  {
    return true;
  }
  // One texel per column as the ray caster reads the table: texel i at
  // the normalised scalar (i + 0.5) / columns, as the table's column i.
  vtkNew<vtkDoubleArray> maxima;
  vtkPeelTransferFunction2D::ComputeColumnMaxima(table, maxima);
  const int columns = static_cast<int>(maxima->GetNumberOfTuples());
  std::vector<float> texels(static_cast<size_t>(columns));
  for (int i = 0; i < columns; ++i)
  {
    texels[i] = static_cast<float>(maxima->GetValue(i));
  }
  if (!this->Visibility)
  {
    this->Visibility = MakeTexture(window);
  }
  this->Visibility->SetMinificationFilter(filter);
  this->Visibility->SetMagnificationFilter(filter);
  if (!this->Visibility->Create2DFromRaw(columns, 1, 1, VTK_FLOAT, texels.data()))
  {
    vtkErrorMacro("Could not create the 2D transfer function's visibility texture.");
    this->Visibility = nullptr;
    return false;
  }
  this->UploadedVisibility = table;
  this->UploadedVisibilityTime = table->GetMTime();
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelTextures::Activate(
  const vtkPeelShaderInjector::Configuration& configuration, vtkPeelShaderInjector* shader)
{
  this->Deactivate();
  const std::pair<bool, std::pair<vtkTextureObject*, vtkPeelShaderInjector::Uniform>> used[] = {
    { !configuration.Analytic, { this->Template, vtkPeelShaderInjector::Template } },
    { configuration.SeparateTransferFunction,
      { this->TransferFunction, vtkPeelShaderInjector::TransferFunction } },
    { configuration.TransferFunction2D, { this->Visibility, vtkPeelShaderInjector::Visibility } },
    { configuration.Feature, { this->Feature, vtkPeelShaderInjector::Feature } },
  };
  for (const auto& entry : used)
  {
    vtkTextureObject* texture = entry.second.first;
    if (entry.first && texture)
    {
      texture->Activate();
      shader->SetSamplerUnit(entry.second.second, texture->GetTextureUnit());
      this->Active.push_back(texture);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPeelTextures::Deactivate()
{
  for (vtkTextureObject* texture : this->Active)
  {
    texture->Deactivate();
  }
  this->Active.clear();
}

//------------------------------------------------------------------------------
void vtkPeelTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Deactivate();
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
  if (this->Visibility)
  {
    this->Visibility->ReleaseGraphicsResources(window);
    this->Visibility = nullptr;
  }
  this->UploadedVisibility = nullptr;
  this->UploadedVisibilityTime = 0;
  this->UploadedFeature = nullptr;
  this->UploadedFeatureTime = 0;
  this->UploadedTemplates.clear();
  this->UploadedTemplateTimes.clear();
  this->UploadedDimensions.clear();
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
  os << indent << "Visibility: " << this->Visibility.Get() << "\n";
  os << indent << "NumberOfTemplateUploads: " << this->NumberOfTemplateUploads << "\n";
}
