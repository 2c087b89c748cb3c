// The pipeline information vtkPeelDeformFilter reads: its requested extent
// and the input's grid frame. Private to the filter.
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
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelDeformPipeline.h
