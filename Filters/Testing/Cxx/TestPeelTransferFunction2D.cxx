// vtkPeelTransferFunction2D: the visibility rule of a 2D transfer function
// (each column's largest opacity at the column's scalar value over the
// range, linear between, constant beyond; small tables read as the ray
// caster resamples them), its refusals (no table, no or
// wrong scalars, a volume, an empty or non-finite range: opacity and table
// unchanged), and that the table is never modified.
#include "PeelTestCheck.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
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
  // A table the ray caster reads as it is (1024 columns, one row): column
  // i is visible from 256 on, rising (i - 256) / 768, and negative opacity
  // at 1000 and beyond reads as none.
  auto table = MakeTable(1024, 1,
    [](int i, int)
    { return i >= 1000 ? -0.5f : (i >= 256 ? static_cast<float>(i - 256) / 768.f : 0.f); });
  const uint64_t hash = peeltest::HashScalars(table);
  Check(vtkPeelTransferFunction2D::Check(table).empty(), "a 1024 x 1 RGBA float table is usable");

  vtkNew<vtkPiecewiseFunction> opacity;
  const double range[2] = { 100.0, 612.0 }; // half a unit per column
  Check(vtkPeelTransferFunction2D::ComputeVisibility(table, range, opacity),
    "ComputeVisibility succeeds on a usable table");
  Check(opacity->GetSize() == 1024, "one point per column");
  // Column i's centre at 100 + (i + 0.5) / 2.
  const auto centre = [](int i) { return 100.0 + (i + 0.5) / 2.0; };
  Check(Near(opacity->GetValue(centre(100)), 0.0), "a column without opacity is not visible");
  Check(Near(opacity->GetValue(centre(640)), 384.0 / 768.0), "a column takes its opacity");
  Check(Near(opacity->GetValue(0.5 * (centre(640) + centre(641))), 384.5 / 768.0),
    "linear between column centres");
  Check(Near(opacity->GetValue(centre(1010)), 0.0), "negative opacity shows nothing");
  Check(Near(opacity->GetValue(0.0), 0.0) && Near(opacity->GetValue(1000.0), 0.0),
    "constant beyond the first and last centres");
  Check(opacity->GetClamping() != 0, "the function clamps");
  Check(peeltest::HashScalars(table) == hash, "the table is not modified");

  // A small table is read as the ray caster resamples it (1024 x 1024,
  // vtkImageResize's windowed sinc): column 8 of 16 visible at the largest
  // gradient only. Its maxima are 1024 columns, visible where column 8
  // lies (512 to 575) and nowhere beyond the kernel's reach of three input
  // columns from it, and the table is not modified.
  auto small = MakeTable(16, 3, [](int i, int j) { return (i == 8 && j == 2) ? 0.8f : 0.f; });
  const uint64_t smallHash = peeltest::HashScalars(small);
  vtkNew<vtkDoubleArray> maxima;
  Check(vtkPeelTransferFunction2D::ComputeColumnMaxima(small, maxima) &&
      maxima->GetNumberOfTuples() == 1024,
    "a 16 x 3 table is read as 1024 columns");
  double atVisible = 0.0, farAway = 0.0;
  for (vtkIdType i = 0; i < maxima->GetNumberOfTuples(); ++i)
  {
    const double v = maxima->GetValue(i);
    atVisible = (i >= 512 && i < 576) ? std::max(atVisible, v) : atVisible;
    farAway = (i < 256 || i >= 832) ? std::max(farAway, std::abs(v)) : farAway;
  }
  std::cout << "resampled 16 x 3 table: largest opacity " << atVisible << " at its column, "
            << farAway << " beyond the kernel's reach\n";
  Check(atVisible > 0.5, "the resampled table is visible where its column is");
  Check(farAway == 0.0, "and not beyond the kernel's reach");
  Check(peeltest::HashScalars(small) == smallHash, "the small table is not modified");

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

  // One column, one row: visible everywhere.
  auto single = MakeTable(1, 1, [](int, int) { return 0.5f; });
  Check(vtkPeelTransferFunction2D::ComputeVisibility(single, range, opacity) &&
      Near(opacity->GetValue(100.0), 0.5) && Near(opacity->GetValue(612.0), 0.5),
    "a one-point table is one constant");
  return peeltest::Result();
}
