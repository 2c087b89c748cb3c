#include "vtkPeelInputCheck.h"

#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPeelCameraOrientation.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
// The scalars the mapper draws (its scalar mode and array), as the ray
// caster finds them; cellFlag as vtkAbstractMapper::GetScalars sets it.
vtkDataArray* MapperScalars(vtkVolumeMapper* mapper, int& cellFlag)
{
  vtkDataSet* input = mapper->GetInput();
  return input
    ? vtkAbstractMapper::GetScalars(input, mapper->GetScalarMode(), mapper->GetArrayAccessMode(),
        mapper->GetArrayId(), mapper->GetArrayName(), cellFlag)
    : nullptr;
}

std::string DimensionsText(const int dims[3])
{
  return std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
}

// The stock shader's ray never leaves a box of no thickness when every ray
// runs exactly along its flat axis (seen to hang from 1e-14 rad off the
// axis; 1e-10 rad finishes): a margin far below any visible angle.
const double FlatViewTolerance = 1e-6;

std::string FlatViewProblem(vtkImageData* image, vtkRenderer* ren, vtkVolume* vol)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkCamera* camera = ren && vol ? ren->GetActiveCamera() : nullptr;
  if (!camera || !camera->GetParallelProjection())
  {
    return std::string();
  }
  const double* centre = image->GetCenter();
  double view[3];
  if (!vtkPeelCameraOrientation::ComputeViewVector(ren, vol, centre, view))
  {
    return std::string();
  }
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  double along[3], length = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    along[axis] = 0.0;
    for (int row = 0; row < 3; ++row)
    {
      along[axis] += direction->GetElement(row, axis) * view[row];
    }
    length += along[axis] * along[axis];
  }
  length = std::sqrt(length);
  for (int flat = 0; flat < 3; ++flat)
  {
    const int a = (flat + 1) % 3, b = (flat + 2) % 3;
    if (dims[flat] == 1 && length > 0.0 &&
      std::hypot(along[a], along[b]) <= FlatViewTolerance * length)
    {
      return "The input is a 2D image (" + DimensionsText(dims) +
        ") seen exactly along its flat axis by a parallel camera, a frame VTK's ray caster "
        "never finishes; nothing is drawn until the camera turns.";
    }
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
std::string vtkPeelInputCheck::InputProblem(vtkDataSet* input, vtkDataArray* scalars)
{
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  if (!image)
  {
    return "the input is not a vtkImageData";
  }
  if (!scalars)
  {
    return "the input has no scalars";
  }
  int dims[3];
  image->GetDimensions(dims);
  // At least two points along every axis: something the peel can cut.
  if (!(dims[0] > 1 && dims[1] > 1 && dims[2] > 1))
  {
    return "the input is a 2D image (" + DimensionsText(dims) + ") and the peel needs a volume";
  }
  const double* s = image->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(s[axis] > 0.0) || !std::isfinite(s[axis]))
    {
      std::ostringstream spacing;
      spacing << "the input's spacing must be positive and finite; it is (" << s[0] << ", " << s[1]
              << ", " << s[2] << ")";
      return spacing.str();
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkPeelInputCheck::PropertyProblem(vtkVolumeProperty* property)
{
  if (!property)
  {
    return std::string();
  }
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    const std::string table = vtkPeelTransferFunction2D::Check(property->GetTransferFunction2D(0));
    if (!table.empty())
    {
      return table;
    }
  }
  else if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return "only 1D and 2D transfer functions are supported";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkPeelInputCheck::ScalarCountProblem(
  vtkDataSet* input, vtkDataArray* scalars, bool cellFlag)
{
  const vtkIdType expected =
    input ? (cellFlag ? input->GetNumberOfCells() : input->GetNumberOfPoints()) : 0;
  if (!scalars || scalars->GetNumberOfTuples() == expected)
  {
    return std::string();
  }
  std::ostringstream message;
  message << "The input's scalars have " << scalars->GetNumberOfTuples() << " values for "
          << expected << (cellFlag ? " cells" : " points") << "; nothing is drawn.";
  return message.str();
}

//------------------------------------------------------------------------------
std::string vtkPeelInputCheck::DrawProblem(
  vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol)
{
  if (mapper->GetNumberOfInputConnections(0) == 0)
  {
    return "The mapper has no input (SetInputData or SetInputConnection); nothing is drawn.";
  }
  if (!ren || !vol)
  {
    return std::string();
  }
  mapper->GetInputAlgorithm()->Update();
  vtkDataSet* input = mapper->GetInput();
  int cellFlag = 0;
  const char* arrayName = mapper->GetArrayName();
  vtkDataArray* scalars = MapperScalars(mapper, cellFlag);
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  if (!image)
  {
    return std::string();
  }
  if (!scalars)
  {
    return "The input has no point or cell scalars (array \"" +
      std::string(arrayName ? arrayName : "") + "\", id " + std::to_string(mapper->GetArrayId()) +
      "); nothing is drawn.";
  }
  if (cellFlag == 2)
  {
    return "The input's scalars are field data, and only point or cell scalars can be drawn; "
           "nothing is drawn.";
  }
  const int type = scalars->GetDataType();
  if (type == VTK_CHAR || type == VTK_BIT || type == VTK_ID_TYPE || type == VTK_STRING)
  {
    return std::string("The input's scalars are of type ") + scalars->GetDataTypeAsString() +
      ", which VTK's ray caster cannot draw (VTK_CHAR: use VTK_SIGNED_CHAR or "
      "VTK_UNSIGNED_CHAR); nothing is drawn.";
  }
  const int components = scalars->GetNumberOfComponents();
  vtkVolumeProperty* property = vol ? vol->GetProperty() : nullptr;
  if (components < 1 || components > 4 ||
    (property && !property->GetIndependentComponents() && components % 2 == 1))
  {
    return "The input's scalars have " + std::to_string(components) +
      " components: VTK's ray caster draws 1 to 4 independent components, or 2 or 4 dependent "
      "ones; nothing is drawn.";
  }
  const std::string count = ScalarCountProblem(input, scalars, cellFlag == 1);
  if (!count.empty())
  {
    return count;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (cellFlag == 1 && !(dims[0] > 1 && dims[1] > 1 && dims[2] > 1))
  {
    return "The input has cell scalars on a 2D image (" + DimensionsText(dims) +
      " points), whose cells give VTK's ray caster no 3D texture; nothing is drawn.";
  }
  // A zero step along an axis with samples: the stock ray caster's frame
  // can then never finish (it does for some views, not for others).
  const double* spacing = image->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (spacing[axis] == 0.0 && dims[axis] > 1)
    {
      std::ostringstream text;
      text << "The input's spacing is (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
           << "): a zero spacing can keep VTK's ray caster from ever finishing a "
              "frame; nothing is drawn.";
      return text.str();
    }
  }
  // VTK's ray caster reads its mask input as a texture of the input's size:
  // a mask on another extent, or without scalars, is read out of bounds.
  auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper);
  if (vtkImageData* mask = gpu ? gpu->GetMaskInput() : nullptr)
  {
    int maskCell = 0;
    vtkDataArray* maskScalars = vtkAbstractMapper::GetScalars(mask, mapper->GetScalarMode(),
      mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), maskCell);
    const int* e = mask->GetExtent();
    const int* f = image->GetExtent();
    if (!std::equal(e, e + 6, f) || !maskScalars ||
      maskScalars->GetNumberOfTuples() != mask->GetNumberOfPoints())
    {
      std::ostringstream text;
      text << "The mask input (SetMaskInput) must have point scalars on the input's extent ("
           << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << " " << f[4] << " " << f[5]
           << "); its extent is (" << e[0] << " " << e[1] << " " << e[2] << " " << e[3] << " "
           << e[4] << " " << e[5] << ")"
           << (maskScalars ? "" : " and it has no scalars the mapper reads")
           << ": VTK's ray caster would read it out of bounds; nothing is drawn.";
      return text.str();
    }
  }
  // VTK's ray caster declares the slice's intersection only for a plane:
  // slice blending with another slice function, or none, fails to compile.
  if (mapper->GetBlendMode() == vtkVolumeMapper::SLICE_BLEND && property &&
    !vtkPlane::SafeDownCast(property->GetSliceFunction()))
  {
    return std::string("Slice blending needs a vtkPlane as the volume property's slice function "
                       "(vtkVolumeProperty::SetSliceFunction); it has ") +
      (property->GetSliceFunction()
          ? std::string("a ") + property->GetSliceFunction()->GetClassName()
          : std::string("none")) +
      ", and VTK's ray caster cannot compile its shader then; nothing is drawn.";
  }
  // Nor for independent components, whose opacity and colour take the
  // component.
  if (mapper->GetBlendMode() == vtkVolumeMapper::SLICE_BLEND && property &&
    property->GetIndependentComponents() && components > 1)
  {
    return "Slice blending of " + std::to_string(components) +
      " independent components: VTK's ray caster cannot compile its shader (its slice looks "
      "up one component's opacity and colour); draw them dependent "
      "(IndependentComponentsOff) or one component; nothing is drawn.";
  }
  // Nor a 2D transfer function on several independent components: VTK 9.1
  // declares its gradient cache for one component and reads one per
  // component; from 9.2 on its lookup per component misses a semicolon.
  if (property && property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D &&
    property->GetIndependentComponents() && components > 1)
  {
    return "A 2D transfer function on " + std::to_string(components) +
      " independent components: VTK " VTK_VERSION "'s ray caster cannot compile its shader; "
      "draw them dependent (IndependentComponentsOff) or one component; nothing is drawn.";
  }
  // A direction matrix that maps the grid onto a plane (or NaN) places the
  // image nowhere: the ray caster draws nothing, and every matrix the peel
  // derives from it is singular.
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  const double determinant = direction->Determinant();
  if (!(std::abs(determinant) > 1e-12) || !std::isfinite(determinant))
  {
    std::ostringstream text;
    text << "The input's direction matrix is singular (determinant " << determinant
         << "): it maps the image onto a plane or nowhere; nothing is drawn.";
    return text.str();
  }
  return FlatViewProblem(image, ren, vol);
}

//------------------------------------------------------------------------------
std::string vtkPeelInputCheck::PeelProblem(vtkPeelVolumeMapper* mapper, vtkVolume* vol)
{
  vtkDataSet* input = mapper->GetInput();
  int cellFlag = 0;
  vtkDataArray* scalars = MapperScalars(mapper, cellFlag);
  std::string problem = InputProblem(input, scalars);
  if (problem.empty())
  {
    problem = PeelInputError(mapper, vol);
  }
  if (problem.empty() && mapper->GetPartitioned())
  {
    problem = "partitioned volumes are not supported";
  }
  if (problem.empty() && mapper->GetMaskInput() &&
    mapper->GetMaskType() != vtkGPUVolumeRayCastMapper::BinaryMaskType)
  {
    // A label map selects a transfer function per label in its own lookup,
    // which the peel's sampling does not replace yet.
    problem = "label-map mask inputs (SetMaskTypeToLabelMap) are not supported yet";
  }
  if (problem.empty() && (mapper->GetUseDepthPass() || mapper->GetRenderToImage()))
  {
    problem = "the depth pass and render-to-image modes are not supported";
  }
  if (problem.empty())
  {
    problem = PropertyProblem(vol->GetProperty());
  }
  if (problem.empty() && scalars && scalars->GetNumberOfComponents() > 1 &&
    (mapper->GetPeeledColor() || mapper->GetPeeledScalarOpacity()))
  {
    problem = "the flap's own transfer function (SetPeeledColor, SetPeeledScalarOpacity) is "
              "for one-component scalars, and these have " +
      std::to_string(scalars->GetNumberOfComponents());
  }
  const char* yAxis = mapper->GetTransfer2DYAxisArray();
  if (problem.empty() && vol->GetProperty() &&
    vol->GetProperty()->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D && yAxis &&
    (input->GetPointData()->HasArray(yAxis) || input->GetCellData()->HasArray(yAxis)))
  {
    // The second axis is then another array (the ray caster ignores a name
    // the input does not have), read at the unpeeled position in the ray
    // caster's own lookups.
    problem = "2D transfer functions over a second array (SetTransfer2DYAxisArray) are not "
              "supported yet";
  }
  return problem;
}

//------------------------------------------------------------------------------
std::string vtkPeelInputCheck::PeelInputError(vtkVolumeMapper* mapper, vtkVolume* vol)
{
  vtkVolumeProperty* property = vol ? vol->GetProperty() : nullptr;
  int cellFlag = 0;
  vtkDataArray* scalars = MapperScalars(mapper, cellFlag);
  if (!property || !scalars || scalars->GetNumberOfComponents() == 1 ||
    property->GetIndependentComponents())
  {
    return std::string();
  }
  // Dependent components are drawn as colour (RGBA) or luminance with
  // opacity (LA), with no scalar to put on a 2D table's first axis.
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    return "a 2D transfer function is set on " + std::to_string(scalars->GetNumberOfComponents()) +
      " dependent components (IndependentComponentsOff), which are drawn as colour, not through "
      "a table";
  }
  return std::string();
}
