/**
 * @file vtkPeelMatrix.h
 * @brief conversions between vtkMatrix4x4 and GLM's column-major dmat4
 *
 * vtkMatrix4x4 stores rows, GLM stores columns: m[c][r] = M(r, c). Private
 * to PeelAway's implementation files.
 */

#ifndef vtkPeelMatrix_h
#define vtkPeelMatrix_h

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"

#include <glm/glm.hpp>

#include <cmath>

namespace vtkPeelMatrix
{
/// Whether every entry survives the conversion to the shader's float.
inline bool FitsFloat(vtkMatrix4x4* m)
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

inline glm::dmat4 ToGlm(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

/**
 * Grid space to data space for an image whose grid starts at origin and is
 * turned by direction: grid space is origin + index * spacing (the image's
 * points without its direction matrix), data space is origin + direction *
 * (index * spacing), VTK's physical space. The direction turns the grid
 * about the origin.
 */
inline glm::dmat4 GridToData(const double origin[3], vtkMatrix3x3* direction)
{
  glm::dmat4 g(1.0);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      g[c][r] = direction->GetElement(r, c);
    }
  }
  const glm::dvec3 o(origin[0], origin[1], origin[2]);
  g[3] = glm::dvec4(o - glm::dmat3(g) * o, 1.0);
  return g;
}
inline glm::dmat4 GridToData(vtkImageData* image)
{
  return GridToData(image->GetOrigin(), image->GetDirectionMatrix());
}
inline void FromGlm(const glm::dmat4& g, vtkMatrix4x4* m)
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      m->SetElement(r, c, g[c][r]);
    }
  }
}
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelMatrix.h
