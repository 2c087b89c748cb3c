#include "vtkPeelProxyGeometry.h"

#include "vtkMatrix4x4.h"
#include "vtkPeel.h"
#include "vtkPeelMath.h"
#include "vtkPeelMatrix.h"

#include <algorithm>

namespace
{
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
void vtkPeelProxyGeometry::Capture(vtkVolumeTexture::VolumeBlock* block)
{
  if (!std::equal(block->VolumeGeometry, block->VolumeGeometry + 24, this->Installed))
  {
    std::copy(block->VolumeGeometry, block->VolumeGeometry + 24, this->Original);
  }
}

//------------------------------------------------------------------------------
void vtkPeelProxyGeometry::Install(vtkVolumeTexture* texture, vtkVolumeTexture::VolumeBlock* block,
  const std::vector<vtkPeel*>& peels, const glm::dmat4& gridToData, vtkMatrix4x4* dataToTex,
  float rayBoxMin[3], float rayBoxMax[3])
{
  // A template box far larger than the volume must not make rays march
  // through all of it: only what the flaps can carry material into.
  // In the ray caster's dataset space, the grid's, where the box is
  // axis-aligned: each peel's matrix is taken there.
  const glm::dmat4 dataToGrid = glm::inverse(gridToData);
  double unionBounds[6];
  CornerBounds(this->Original, unionBounds);
  for (vtkPeel* peel : peels)
  {
    double below[6];
    std::copy(unionBounds, unionBounds + 6, below);
    vtkPeelMath::PeeledBounds(dataToGrid * vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix()),
      peel->IsRigid(), vtkPeelMath::AngleFromDegrees<double>(peel->GetAngle()), below, unionBounds);
  }
  double corners[24];
  BoxCorners(unionBounds, corners);
  if (!std::equal(corners, corners + 24, block->VolumeGeometry))
  {
    std::copy(corners, corners + 24, block->VolumeGeometry);
    // Tells the ray caster to rebuild its proxy polydata from the geometry.
    texture->UploadTime.Modified();
  }
  std::copy(corners, corners + 24, this->Installed);
  std::fill(rayBoxMin, rayBoxMin + 3, VTK_FLOAT_MAX);
  std::fill(rayBoxMax, rayBoxMax + 3, -VTK_FLOAT_MAX);
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec4 q =
      gridToData * glm::dvec4(corners[3 * i], corners[3 * i + 1], corners[3 * i + 2], 1.0);
    const double p[4] = { q.x, q.y, q.z, 1.0 };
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
void vtkPeelProxyGeometry::Restore(vtkVolumeTexture* texture)
{
  vtkVolumeTexture::VolumeBlock* block = texture ? texture->GetCurrentBlock() : nullptr;
  if (block && std::equal(block->VolumeGeometry, block->VolumeGeometry + 24, this->Installed))
  {
    std::copy(this->Original, this->Original + 24, block->VolumeGeometry);
    texture->UploadTime.Modified();
  }
}
