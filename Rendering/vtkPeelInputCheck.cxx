#include "vtkPeelInputCheck.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <sstream>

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
  if (scalars->GetNumberOfComponents() != 1)
  {
    return "the scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
      " components and the peel needs one";
  }
  int dims[3];
  image->GetDimensions(dims);
  // At least two points along every axis: something the peel can cut.
  if (!(dims[0] > 1 && dims[1] > 1 && dims[2] > 1))
  {
    return "the input is a 2D image (" + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
      "x" + std::to_string(dims[2]) + ") and the peel needs a volume";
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
  if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return "only 1D transfer functions are supported";
  }
  if (property->HasGradientOpacity())
  {
    // vtkVolumeProperty::GetGradientOpacity and DeepCopy create a default
    // function where there was none: say how to remove it.
    return "gradient opacity is not supported (the volume property has a gradient opacity "
           "function, which vtkVolumeProperty::GetGradientOpacity and DeepCopy create; "
           "SetGradientOpacity(nullptr) removes it)";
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
