// The pipeline information vtkPeelDeformFilter reads and gives: its
// requested extent, the input's grid frame and the grown output extent.
// Private to the filter.
#ifndef vtkPeelDeformPipeline_h
#define vtkPeelDeformPipeline_h

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeelMatrix.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

namespace vtkPeelDeformPipeline
{
/// The requested output extent within the whole extent: a request left from
/// a failed update (the pipeline keeps it) can be larger than the output.
inline void RequestedExtent(vtkInformation* outInfo, int extent[6])
{
  int whole[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  for (int axis = 0; axis < 3; ++axis)
  {
    extent[2 * axis] = std::max(extent[2 * axis], whole[2 * axis]);
    extent[2 * axis + 1] = std::min(extent[2 * axis + 1], whole[2 * axis + 1]);
  }
}

/// Data space to the input's grid space (origin + index * spacing), from
/// the pipeline's origin and direction (none: identity).
inline void DataToGrid(vtkInformation* inInfo, const double origin[3], vtkMatrix4x4* dataToGrid)
{
  vtkNew<vtkMatrix3x3> direction;
  if (inInfo->Has(vtkDataObject::DIRECTION()))
  {
    direction->DeepCopy(inInfo->Get(vtkDataObject::DIRECTION()));
  }
  vtkPeelMatrix::FromGlm(glm::inverse(vtkPeelMatrix::GridToData(origin, direction)), dataToGrid);
}

/// Grows the output extent on the input's lattice (origin, spacing) to hold
/// the template boxes (box) as far as the flaps can carry the input's
/// material into them (peeled, vtkPeelStack::GetPeeledBounds): beyond that
/// the output is empty whatever the box's size, so the output grows with
/// the box only up to that reach. Never more than 4096 points beyond the
/// input.
inline void GrowExtent(const double box[6], const double peeled[6], const double origin[3],
  const double spacing[3], int extent[6])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double first = std::max(box[2 * axis], peeled[2 * axis]);
    const double last = std::min(box[2 * axis + 1], peeled[2 * axis + 1]);
    double lo = std::floor((first - origin[axis]) / spacing[axis]);
    double hi = std::ceil((last - origin[axis]) / spacing[axis]);
    // Bounds that overflow to infinities give NaN here: no growth.
    lo = std::isnan(lo) ? extent[2 * axis] : lo;
    hi = std::isnan(hi) ? extent[2 * axis + 1] : hi;
    extent[2 * axis] = static_cast<int>(
      std::max(std::min(lo, static_cast<double>(extent[2 * axis])), extent[2 * axis] - 4096.0));
    extent[2 * axis + 1] = static_cast<int>(std::min(
      std::max(hi, static_cast<double>(extent[2 * axis + 1])), extent[2 * axis + 1] + 4096.0));
  }
}
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelDeformPipeline.h
