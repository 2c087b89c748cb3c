#include "vtkPeelTransferFunction2D.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPeelTransferFunction2D);

//------------------------------------------------------------------------------
std::string vtkPeelTransferFunction2D::Check(vtkImageData* table)
{
  if (!table)
  {
    return "there is no 2D transfer function";
  }
  vtkDataArray* scalars = table->GetPointData()->GetScalars();
  if (!scalars)
  {
    return "the 2D transfer function has no point scalars";
  }
  if (!vtkFloatArray::SafeDownCast(scalars) || scalars->GetNumberOfComponents() != 4)
  {
    return "the 2D transfer function's scalars are " +
      std::to_string(scalars->GetNumberOfComponents()) + " components of " +
      scalars->GetDataTypeAsString() + ", not 4 of float (RGBA)";
  }
  int dims[3];
  table->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] != 1 ||
    scalars->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return "the 2D transfer function must be one slice of at least 1 x 1 points with one RGBA "
           "value each; it is " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
      " points with " + std::to_string(scalars->GetNumberOfTuples()) + " values";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkPeelTransferFunction2D::ComputeVisibility(
  vtkImageData* table, const double range[2], vtkPiecewiseFunction* opacity)
{
  if (!opacity || !Check(table).empty() || !std::isfinite(range[0]) || !std::isfinite(range[1]) ||
    !(range[1] > range[0]))
  {
    return false;
  }
  int dims[3];
  table->GetDimensions(dims);
  auto* values = vtkFloatArray::SafeDownCast(table->GetPointData()->GetScalars());
  std::vector<double> maxima(static_cast<size_t>(dims[0]), 0.0);
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const double alpha = values->GetTypedComponent(static_cast<vtkIdType>(j) * dims[0] + i, 3);
      // NaN opacity shows nothing (the ray caster's texture clamps it to 0).
      maxima[i] = alpha > maxima[i] ? alpha : maxima[i];
    }
  }
  opacity->RemoveAllPoints();
  for (int i = 0; i < dims[0]; ++i)
  {
    const double x = range[0] + (i + 0.5) / dims[0] * (range[1] - range[0]);
    opacity->AddPoint(x, maxima[i]);
  }
  opacity->ClampingOn();
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunction2D::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
