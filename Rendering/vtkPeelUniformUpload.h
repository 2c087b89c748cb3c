/**
 * @file vtkPeelUniformUpload.h
 * @brief the values vtkPeelVolumeMapper uploads to the peel shader's
 * uniforms that take more than a copy: the gradient rule's reaches and
 * matrices, and the feature texture's frame
 *
 * Uploads go through vtkPeelShaderInjector::SetUniform by the uniform
 * table's rows. Private to vtkPeelVolumeMapper.
 */

#ifndef vtkPeelUniformUpload_h
#define vtkPeelUniformUpload_h

#include <glm/glm.hpp> // For glm::dmat4

#include <vector>

class vtkImageData;
class vtkMatrix4x4;
class vtkPeel;
class vtkPeelShaderInjector;

namespace vtkPeelUniformUpload
{
/// A vtkMatrix4x4 as GLSL reads a custom matrix uniform.
void PackMatrix(vtkMatrix4x4* m, float values[16]);

/// One float per peel.
template <typename Value>
std::vector<float> PerPeel(const std::vector<vtkPeel*>& peels, Value value)
{
  std::vector<float> values;
  for (vtkPeel* peel : peels)
  {
    values.push_back(value(peel));
  }
  return values;
}

/**
 * The gradient rule's per-peel reach, R^-1 and J^T (vtkPeelReachMath.h) for
 * peels applied in order on a volume of the given spacing; binaryTemplate:
 * regions from the template's nearest grid point; feature: the feature
 * reaches too. The ray caster's gradients live in its dataset space, the
 * image's grid space: dataToGrid takes the peels' matrices there.
 */
void GradientRule(vtkPeelShaderInjector* shader, const std::vector<vtkPeel*>& peels,
  const glm::dmat4& dataToGrid, const double spacing[3], bool binaryTemplate, bool feature);

/// Volume texture coordinates -> the feature texture's coordinates, for a
/// mask on the volume's grid.
void FeatureFrame(vtkPeelShaderInjector* shader, vtkImageData* mask, vtkMatrix4x4* texToData);
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelUniformUpload.h
