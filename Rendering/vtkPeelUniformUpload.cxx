#include "vtkPeelUniformUpload.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelReachMath.h"
#include "vtkPeelShaderInjector.h"

namespace
{
// A 3x3 matrix as the linear part of a packed 4x4.
void PackRows3(const vtkPeelMath::Rows3& a, float* values)
{
  double m[4][4] = {};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = a[r][c];
    }
  }
  m[3][3] = 1.0;
  vtkPeelShaderInjector::PackMatrix(m, values);
}
}

//------------------------------------------------------------------------------
void vtkPeelUniformUpload::PackMatrix(vtkMatrix4x4* m, float values[16])
{
  vtkPeelShaderInjector::PackMatrix(m->Element, values);
}

//------------------------------------------------------------------------------
void vtkPeelUniformUpload::GradientRule(vtkPeelShaderInjector* shader,
  const std::vector<vtkPeel*>& peels, const glm::dmat4& dataToGrid, const double spacing[3],
  bool binaryTemplate, bool feature)
{
  std::vector<vtkPeelMath::ReachInput> inputs;
  for (vtkPeel* peel : peels)
  {
    vtkPeelMath::ReachInput input;
    vtkNew<vtkMatrix4x4> templateToGrid;
    vtkPeelMatrix::FromGlm(
      dataToGrid * vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix()), templateToGrid);
    vtkNew<vtkMatrix4x4> gridToTemplate;
    vtkMatrix4x4::Invert(templateToGrid, gridToTemplate);
    input.TemplateToData = vtkPeelMath::LinearPart(templateToGrid->Element);
    input.DataToTemplate = vtkPeelMath::LinearPart(gridToTemplate->Element);
    input.AngleDegrees = peel->GetAngle();
    input.Rigid = peel->IsRigid();
    const int* res = peel->GetTemplateResolution();
    input.Resolution = glm::ivec3(res[0], res[1], res[2]);
    inputs.push_back(input);
  }
  const std::vector<vtkPeelMath::Reach> reaches = vtkPeelMath::ComputeReaches(
    inputs, glm::dvec3(spacing[0], spacing[1], spacing[2]), binaryTemplate);

  const size_t count = reaches.size();
  std::vector<float> gradient(count), featureReach(2 * count);
  std::vector<float> rotations(16 * count), transforms(16 * count);
  for (size_t k = 0; k < count; ++k)
  {
    gradient[k] = static_cast<float>(reaches[k].Gradient);
    featureReach[2 * k] = static_cast<float>(reaches[k].FeatureHere);
    featureReach[2 * k + 1] = static_cast<float>(reaches[k].FeatureSource);
    PackRows3(reaches[k].InverseRotation, rotations.data() + 16 * k);
    PackRows3(reaches[k].GradientTransform, transforms.data() + 16 * k);
  }
  shader->SetUniform(vtkPeelShaderInjector::GradientReach, gradient);
  shader->SetUniform(vtkPeelShaderInjector::InverseRotation, rotations);
  shader->SetUniform(vtkPeelShaderInjector::GradientTransform, transforms);
  if (feature)
  {
    shader->SetUniform(vtkPeelShaderInjector::FeatureReach, featureReach);
  }
}

//------------------------------------------------------------------------------
void vtkPeelUniformUpload::FeatureFrame(
  vtkPeelShaderInjector* shader, vtkImageData* mask, vtkMatrix4x4* texToData)
{
  // The mask's point index -> the feature texture's coordinates
  // (point-centred texels: (i - first + 0.5) / n; the extent need not start
  // at 0, a cropped image's does not).
  int dims[3];
  mask->GetDimensions(dims);
  const int* extent = mask->GetExtent();
  vtkNew<vtkMatrix4x4> indexToTex;
  for (int axis = 0; axis < 3; ++axis)
  {
    indexToTex->SetElement(axis, axis, 1.0 / dims[axis]);
    indexToTex->SetElement(axis, 3, (0.5 - extent[2 * axis]) / dims[axis]);
  }
  vtkNew<vtkMatrix4x4> dataToFeature;
  vtkMatrix4x4::Multiply4x4(indexToTex, mask->GetPhysicalToIndexMatrix(), dataToFeature);
  vtkNew<vtkMatrix4x4> texToFeature;
  vtkMatrix4x4::Multiply4x4(dataToFeature, texToData, texToFeature);
  float packed[16];
  PackMatrix(texToFeature, packed);
  shader->SetUniform(vtkPeelShaderInjector::TexToFeature, packed);
}
