/**
 * @file vtkPeelMatrix.h
 * @brief conversions between vtkMatrix4x4 and GLM's column-major dmat4
 *
 * vtkMatrix4x4 stores rows, GLM stores columns: m[c][r] = M(r, c). Private
 * to PeelAway's implementation files.
 */

#ifndef vtkPeelMatrix_h
#define vtkPeelMatrix_h

#include "vtkMatrix4x4.h"

#include <glm/glm.hpp>

namespace vtkPeelMatrix
{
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
