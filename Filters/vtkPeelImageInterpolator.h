/**
 * @file vtkPeelImageInterpolator.h
 * @brief Trilinear interpolation of one scalar component on an image's
 * points (private to PeelAway).
 *
 * f(p) for the CPU paths (vtkPeelDeformFilter, vtkPeelPicker): the value at
 * a data-space point and whether the point lies inside the image's closed
 * extent. Values is anything indexable by the point id (x fastest) that
 * returns a double: a std::vector<double> copy for the threaded filter, or
 * ArrayComponent to read a vtkDataArray in place.
 */

#ifndef vtkPeelImageInterpolator_h
#define vtkPeelImageInterpolator_h

#include "vtkDataArray.h"
#include "vtkImageData.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace vtkPeelImageInterpolator
{

/// One component of a vtkDataArray, read in place.
struct ArrayComponent
{
  vtkDataArray* Array = nullptr;
  int Component = 0;
  double operator[](std::size_t id) const
  {
    return this->Array->GetComponent(static_cast<vtkIdType>(id), this->Component);
  }
};

/// The signed distance that vtkPeelFeatureField's encoded field stores.
struct EncodedDistance
{
  const unsigned char* Values = nullptr;
  double operator[](std::size_t id) const { return this->Values[id] / 16.0 - 8.0; }
};

template <typename Values>
struct Interpolator
{
  Values Data;
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  glm::dvec3 Origin = glm::dvec3(0.0);
  glm::dvec3 Spacing = glm::dvec3(1.0);

  /// Takes the image's extent, origin and spacing (not its values).
  void SetGeometry(vtkImageData* image)
  {
    image->GetExtent(this->Extent);
    const double* origin = image->GetOrigin();
    const double* spacing = image->GetSpacing();
    this->Origin = glm::dvec3(origin[0], origin[1], origin[2]);
    this->Spacing = glm::dvec3(spacing[0], spacing[1], spacing[2]);
  }

  /// f(p) into value; false (value untouched) outside the closed extent.
  bool operator()(const glm::dvec3& p, double& value) const
  {
    const glm::dvec3 g = (p - this->Origin) / this->Spacing;
    int i0[3], n[3];
    double f[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      const int lo = this->Extent[2 * axis], hi = this->Extent[2 * axis + 1];
      n[axis] = hi - lo + 1;
      if (!(g[axis] >= lo && g[axis] <= hi))
      {
        return false;
      }
      if (lo == hi)
      {
        i0[axis] = 0;
        f[axis] = 0.0;
        continue;
      }
      i0[axis] = std::min(static_cast<int>(std::floor(g[axis])) - lo, n[axis] - 2);
      f[axis] = g[axis] - lo - i0[axis];
    }
    double sum = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
      double w = 1.0;
      int idx[3];
      for (int axis = 0; axis < 3; ++axis)
      {
        if (n[axis] == 1 && d[axis])
        {
          w = 0.0;
          break;
        }
        idx[axis] = i0[axis] + d[axis];
        w *= d[axis] ? f[axis] : 1.0 - f[axis];
      }
      if (w != 0.0)
      {
        sum += w *
          this->Data[idx[0] +
            static_cast<std::size_t>(n[0]) * (idx[1] + static_cast<std::size_t>(n[1]) * idx[2])];
      }
    }
    value = sum;
    return true;
  }
};

/**
 * The signed distance (voxels, negative inside) of a data point to a
 * feature of interest, from vtkPeelFeatureField's field: trilinear, as the
 * shader's texture; points outside the field lie outside the feature.
 */
struct FeatureDistance
{
  Interpolator<EncodedDistance> Field;
  double operator()(const glm::dvec3& p) const
  {
    double s;
    return this->Field(p, s) ? s : 1.0;
  }
};

} // namespace vtkPeelImageInterpolator

#endif
// VTK-HeaderTest-Exclude: vtkPeelImageInterpolator.h
