// The pipeline information vtkPeelDeformFilter reads and gives: its
// requested extent, the input's grid frame, the grown output extent, the
// feature's field, the output's scalars, and what an allocation that
// failed asked for.
// Private to the filter.
#ifndef vtkPeelDeformPipeline_h
#define vtkPeelDeformPipeline_h

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeelFeatureField.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelMatrix.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTemplateAliasMacro.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <string>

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

/// The message for an output (the requested extent, every component in
/// float) and a copy of the input (double) that could not be allocated.
inline std::string OutOfMemoryMessage(vtkInformation* outInfo, vtkImageData* input)
{
  int extent[6];
  RequestedExtent(outInfo, extent);
  double points = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    points *= std::max(0.0, static_cast<double>(extent[2 * axis + 1]) - extent[2 * axis] + 1.0);
  }
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  const double values = scalars ? static_cast<double>(scalars->GetNumberOfValues()) : 0.0;
  const double floats = points * (scalars ? scalars->GetNumberOfComponents() : 1);
  std::ostringstream text;
  text << "Out of memory: the output of " << points << " points ("
       << floats * sizeof(float) / 1073741824.0 << " GiB of float) and the copy of the input's "
       << values << " values (" << values * sizeof(double) / 1073741824.0
       << " GiB of double) could not be allocated; use a smaller Subdivision or box, or a "
          "piece of the input.";
  return text.str();
}

/// Why the input's geometry (its whole extent, origin and spacing) cannot
/// be deformed with a subdivision, "" when it can: empty, a 2D image, a
/// spacing not positive and finite, an origin not finite, an extent whose
/// subdivided and grown ends leave the int range.
inline std::string GeometryProblem(
  const int extent[6], const double origin[3], const double spacing[3], int subdivision)
{
  std::ostringstream text;
  // In double: the extent's ends may be as far apart as an int allows.
  double dims[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    dims[axis] = static_cast<double>(extent[2 * axis + 1]) - extent[2 * axis] + 1.0;
  }
  if (dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
  {
    // Said before an update extent could be asked of an empty input.
    text << "The input is empty (extent " << extent[0] << " " << extent[1] << " " << extent[2]
         << " " << extent[3] << " " << extent[4] << " " << extent[5]
         << "): it has no point scalars to deform.";
    return text.str();
  }
  if (dims[0] == 1 || dims[1] == 1 || dims[2] == 1)
  {
    text << "The input is a 2D image (" << dims[0] << "x" << dims[1] << "x" << dims[2]
         << "); the peel needs a volume.";
    return text.str();
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(spacing[axis] > 0.0) || !std::isfinite(spacing[axis]))
    {
      text << "The input's spacing must be positive and finite; got (" << spacing[0] << ", "
           << spacing[1] << ", " << spacing[2] << ").";
      return text.str();
    }
    if (!std::isfinite(origin[axis]))
    {
      text << "The input's origin must be finite; got (" << origin[0] << ", " << origin[1] << ", "
           << origin[2] << ").";
      return text.str();
    }
    // The subdivided extent, grown by up to 4096 points a side, must stay an int.
    const double extentLimit = (VTK_INT_MAX - 4096.0) / subdivision;
    if (!(std::abs(static_cast<double>(extent[2 * axis])) <= extentLimit &&
          std::abs(static_cast<double>(extent[2 * axis + 1])) <= extentLimit))
    {
      text << "The input's extent (" << extent[2 * axis] << ", " << extent[2 * axis + 1]
           << ") is too large to subdivide by " << subdivision << ".";
      return text.str();
    }
  }
  return std::string();
}

/// Float scalars of count points (components each) for the output,
/// allocated here rather than by the array, whose own failure message
/// would come before the filter's and say less: throws std::bad_alloc.
inline vtkSmartPointer<vtkFloatArray> NewFloatScalars(
  const char* name, int components, vtkIdType count)
{
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName(name);
  values->SetNumberOfComponents(components);
  const vtkIdType floats = count * components;
  void* buffer = std::malloc(static_cast<size_t>(floats) * sizeof(float));
  if (!buffer)
  {
    throw std::bad_alloc();
  }
  values->SetArray(static_cast<float*>(buffer), floats, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return values;
}

/// The feature's distance field on the whole input's grid (a streamed
/// piece is part of it) into feature; the problem, if the field cannot be
/// made.
inline std::string ReadFeature(vtkPeelFeatureField* field, vtkInformation* inInfo,
  vtkImageData* input, vtkPeelImageInterpolator::FeatureDistance& feature)
{
  vtkNew<vtkImageData> grid;
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  grid->SetExtent(whole);
  grid->SetOrigin(input->GetOrigin());
  grid->SetSpacing(input->GetSpacing());
  grid->SetDirectionMatrix(input->GetDirectionMatrix());
  const std::string problem = field->Check(grid);
  if (!problem.empty())
  {
    return problem;
  }
  vtkImageData* distances = field->GetField();
  feature.Field.SetGeometry(distances);
  feature.Field.Data.Values =
    vtkUnsignedCharArray::FastDownCast(distances->GetPointData()->GetScalars())->GetPointer(0);
  return std::string();
}

namespace detail
{
template <typename T>
void RoundInto(const float* from, T* to, vtkIdType count)
{
  const bool integral = std::numeric_limits<T>::is_integer;
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double v = integral ? std::floor(from[i] + 0.5) : from[i];
    to[i] = static_cast<T>(std::min(std::max(v, lo), hi));
  }
}
}

/// values as scalars of another type (rounded to the nearest, clamped to
/// the type's range), named and shaped alike.
inline vtkSmartPointer<vtkDataArray> ToScalarType(vtkFloatArray* values, int type)
{
  vtkSmartPointer<vtkDataArray> typed;
  typed.TakeReference(vtkDataArray::CreateDataArray(type));
  typed->SetName(values->GetName());
  typed->SetNumberOfComponents(values->GetNumberOfComponents());
  typed->SetNumberOfTuples(values->GetNumberOfTuples());
  const vtkIdType count = values->GetNumberOfValues();
  switch (type)
  {
    vtkTemplateMacro(detail::RoundInto(
      values->GetPointer(0), static_cast<VTK_TT*>(typed->GetVoidPointer(0)), count));
  }
  return typed;
}
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelDeformPipeline.h
