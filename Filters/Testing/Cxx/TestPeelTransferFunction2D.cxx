// vtkPeelTransferFunction2D: the visibility rule of a 2D transfer function
// (each column's largest opacity at the column's scalar value over the
// range, linear between, constant beyond), its refusals (no table, no or
// wrong scalars, a volume, an empty or non-finite range: opacity and table
// unchanged), and that the table is never modified.
#include "PeelTestCheck.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <array>
#include <cmath>
#include <limits>

namespace
{
using peeltest::Check;

// A table of nx x ny RGBA float points; alpha(i, j) from the callback.
template <typename Alpha>
vtkSmartPointer<vtkImageData> MakeTable(int nx, int ny, Alpha alpha)
{
  auto table = vtkSmartPointer<vtkImageData>::New();
  table->SetDimensions(nx, ny, 1);
  table->AllocateScalars(VTK_FLOAT, 4);
  auto* values = vtkFloatArray::SafeDownCast(table->GetPointData()->GetScalars());
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * nx + i;
      values->SetTypedTuple(id, std::array<float, 4>{ 0.5f, 0.25f, 1.f, alpha(i, j) }.data());
    }
  }
  return table;
}

bool Near(double a, double b)
{
  return std::abs(a - b) < 1e-6;
}
}

int TestPeelTransferFunction2D(int, char*[])
{
  // Columns: 0 never visible, 1 visible only at the largest gradient, 2
  // at every gradient, 3 never (negative opacity reads as none).
  auto table = MakeTable(4, 3,
    [](int i, int j)
    {
      switch (i)
      {
        case 1:
          return j == 2 ? 0.8f : 0.f;
        case 2:
          return 0.1f * (j + 1);
        case 3:
          return -0.5f;
        default:
          return 0.f;
      }
    });
  const uint64_t hash = peeltest::HashScalars(table);
  Check(vtkPeelTransferFunction2D::Check(table).empty(), "a 4 x 3 RGBA float table is usable");

  vtkNew<vtkPiecewiseFunction> opacity;
  const double range[2] = { 100.0, 500.0 };
  Check(vtkPeelTransferFunction2D::ComputeVisibility(table, range, opacity),
    "ComputeVisibility succeeds on a usable table");
  Check(opacity->GetSize() == 4, "one point per column");
  // Column centres at 150, 250, 350, 450.
  Check(Near(opacity->GetValue(150.0), 0.0), "column 0 is never visible");
  Check(Near(opacity->GetValue(250.0), 0.8), "column 1 takes its largest opacity");
  Check(Near(opacity->GetValue(350.0), 0.3), "column 2 takes its largest opacity");
  Check(Near(opacity->GetValue(450.0), 0.0), "negative opacity shows nothing");
  Check(Near(opacity->GetValue(200.0), 0.4), "linear between column centres");
  Check(Near(opacity->GetValue(100.0), 0.0) && Near(opacity->GetValue(600.0), 0.0),
    "constant beyond the first and last centres");
  Check(opacity->GetClamping() != 0, "the function clamps");
  Check(peeltest::HashScalars(table) == hash, "the table is not modified");

  // Refusals leave the function as it was.
  const int before = opacity->GetSize();
  const double empty[2] = { 5.0, 5.0 };
  const double nan[2] = { 0.0, std::numeric_limits<double>::quiet_NaN() };
  Check(!vtkPeelTransferFunction2D::ComputeVisibility(table, empty, opacity), "empty range");
  Check(!vtkPeelTransferFunction2D::ComputeVisibility(table, nan, opacity), "NaN range");
  Check(!vtkPeelTransferFunction2D::ComputeVisibility(nullptr, range, opacity), "no table");
  Check(!vtkPeelTransferFunction2D::ComputeVisibility(table, range, nullptr), "no function");
  Check(opacity->GetSize() == before, "a refusal leaves the function unchanged");

  Check(!vtkPeelTransferFunction2D::Check(nullptr).empty(), "no table is refused");
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(4, 4, 1);
  Check(vtkPeelTransferFunction2D::Check(bare).find("no point scalars") != std::string::npos,
    "a table without scalars is refused by name");
  vtkNew<vtkImageData> doubles;
  doubles->SetDimensions(4, 4, 1);
  doubles->AllocateScalars(VTK_DOUBLE, 4);
  Check(vtkPeelTransferFunction2D::Check(doubles).find("not 4 of float") != std::string::npos,
    "double scalars are refused");
  vtkNew<vtkImageData> rgb;
  rgb->SetDimensions(4, 4, 1);
  rgb->AllocateScalars(VTK_FLOAT, 3);
  Check(!vtkPeelTransferFunction2D::Check(rgb).empty(), "three components are refused");
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(4, 4, 2);
  volume->AllocateScalars(VTK_FLOAT, 4);
  Check(vtkPeelTransferFunction2D::Check(volume).find("one slice") != std::string::npos,
    "a volume is refused");
  Check(!vtkPeelTransferFunction2D::ComputeVisibility(volume, range, opacity) &&
      opacity->GetSize() == before,
    "a refused table leaves the function unchanged");

  // One column: visible everywhere where it has opacity.
  auto single = MakeTable(1, 2, [](int, int j) { return j == 1 ? 0.5f : 0.f; });
  Check(vtkPeelTransferFunction2D::ComputeVisibility(single, range, opacity) &&
      Near(opacity->GetValue(100.0), 0.5) && Near(opacity->GetValue(500.0), 0.5),
    "a one-column table is one constant");
  return peeltest::Result();
}
