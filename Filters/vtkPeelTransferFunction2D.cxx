#include "vtkPeelTransferFunction2D.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageResize.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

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
bool vtkPeelTransferFunction2D::ComputeColumnMaxima(vtkImageData* table, vtkDoubleArray* maxima)
{
  if (!maxima || !Check(table).empty())
  {
    return false;
  }
  int dims[3];
  table->GetDimensions(dims);
  // The ray caster's texture size for the table (vtkOpenGLVolumeLookupTable):
  // the next power of two, at least 1024; a side of one point stays one.
  const int size[2] = { std::max(1024, vtkMath::NearestPowerOfTwo(dims[0])),
    dims[1] > 1 ? std::max(1024, vtkMath::NearestPowerOfTwo(dims[1])) : 1 };
  vtkSmartPointer<vtkImageData> read = table;
  if (size[0] != dims[0] || size[1] != dims[1])
  {
    vtkNew<vtkImageResize> resize;
    resize->SetInputData(table);
    resize->SetResizeMethodToOutputDimensions();
    resize->SetOutputDimensions(size[0], size[1], 1);
    resize->Update();
    read = resize->GetOutput();
  }
  vtkDataArray* values = read->GetPointData()->GetScalars();
  std::vector<double> columns(static_cast<size_t>(size[0]), 0.0);
  for (int j = 0; j < size[1]; ++j)
  {
    for (int i = 0; i < size[0]; ++i)
    {
      const double alpha = values->GetComponent(static_cast<vtkIdType>(j) * size[0] + i, 3);
      // NaN and negative opacity show nothing.
      columns[i] = alpha > columns[i] ? alpha : columns[i];
    }
  }
  maxima->SetNumberOfComponents(1);
  maxima->SetNumberOfTuples(size[0]);
  for (int i = 0; i < size[0]; ++i)
  {
    maxima->SetValue(i, columns[i]);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelTransferFunction2D::ComputeVisibility(
  vtkImageData* table, const double range[2], vtkPiecewiseFunction* opacity)
{
  vtkNew<vtkDoubleArray> maxima;
  if (!opacity || !std::isfinite(range[0]) || !std::isfinite(range[1]) || !(range[1] > range[0]) ||
    !ComputeColumnMaxima(table, maxima))
  {
    return false;
  }
  const vtkIdType columns = maxima->GetNumberOfTuples();
  opacity->RemoveAllPoints();
  for (vtkIdType i = 0; i < columns; ++i)
  {
    const double x = range[0] + (i + 0.5) / columns * (range[1] - range[0]);
    opacity->AddPoint(x, maxima->GetValue(i));
  }
  opacity->ClampingOn();
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelTransferFunction2D::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
