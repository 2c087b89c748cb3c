/**
 * @class   vtkPeelTransferFunction2D
 * @brief   which values a 2D transfer function can show, for a peel's flap
 *
 * A 2D transfer function (vtkVolumeProperty::SetTransferFunction2D) maps a
 * scalar value and its gradient magnitude to colour and opacity: a float
 * RGBA image whose x axis spans the volume's scalar range and whose y axis
 * spans the gradient magnitude. VTK's ray caster reads it at the scalar
 * normalised to that range and at the magnitude of the central differences
 * (data values per voxel) over a quarter of the range, clamped to 1.
 *
 * Where a peel's flap lies over untouched material (region 3,
 * docs/DESIGN.md §3.3.2), the flap shows only where its value can be seen,
 * else what lies below. Under a 1D transfer function a value can be seen
 * where its scalar opacity is not 0. Under a 2D one its opacity depends on
 * the gradient, which is only known once the neighbours are decided, so a
 * value can be seen where some gradient magnitude gives it opacity: the
 * largest opacity of its column of the table (as the ray caster resamples
 * it). ComputeVisibility writes that
 * rule as a scalar opacity function (each column's maximum at the column's
 * scalar value, linear between, constant beyond), which
 * vtkPeelDeformFilter::SetScalarOpacity takes, so that the CPU peel decides
 * region 3 as vtkPeelVolumeMapper's shader does from the same table.
 *
 * @sa
 * vtkPeelDeformFilter vtkPeelVolumeMapper vtkVolumeProperty
 */

#ifndef vtkPeelTransferFunction2D_h
#define vtkPeelTransferFunction2D_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For std::string

class vtkDoubleArray;
class vtkImageData;
class vtkPiecewiseFunction;

class PEELAWAYFILTERS_EXPORT vtkPeelTransferFunction2D : public vtkObject
{
public:
  static vtkPeelTransferFunction2D* New();
  vtkTypeMacro(vtkPeelTransferFunction2D, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * What keeps the table from serving as a 2D transfer function, or an
   * empty string when it can: none, no point scalars, not VTK_FLOAT with 4
   * components (VTK's own rule), or not one slice of at least one point.
   */
  static std::string Check(vtkImageData* table);

  /**
   * The largest opacity of each column of the table as VTK's ray caster
   * reads it, one value per column, into maxima (one component). The ray
   * caster resamples a table to at least 1024 points per side, the next
   * power of two (a side of one point stays one), with vtkImageResize's
   * defaults; so does this, so that a table of any size gives the columns
   * the shader reads. Returns false, with maxima unchanged, if Check fails
   * or maxima is null.
   */
  static bool ComputeColumnMaxima(vtkImageData* table, vtkDoubleArray* maxima);

  /**
   * Replaces the points of opacity by the visibility rule of the table over
   * the scalar range [range[0], range[1]]: the largest opacity of column i
   * of ComputeColumnMaxima's n at range[0] + (i + 0.5) / n * (range[1] -
   * range[0]), where the ray caster's linear lookup reads the column's
   * centre. Returns false, with opacity unchanged, if Check fails, opacity
   * is null or the range is not finite and increasing.
   */
  static bool ComputeVisibility(
    vtkImageData* table, const double range[2], vtkPiecewiseFunction* opacity);

protected:
  vtkPeelTransferFunction2D() = default;
  ~vtkPeelTransferFunction2D() override = default;

private:
  vtkPeelTransferFunction2D(const vtkPeelTransferFunction2D&) = delete;
  void operator=(const vtkPeelTransferFunction2D&) = delete;
};

#endif
