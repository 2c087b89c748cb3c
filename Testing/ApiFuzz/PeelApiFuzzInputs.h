// Inputs and checks of the API-sequence fuzzer: images of every scalar type,
// shape and defect, feature masks, the message capture, the pixel check and
// the resident memory.
#ifndef PeelApiFuzzInputs_h
#define PeelApiFuzzInputs_h

#include "PeelMessageCapture.h"
#include "PeelTestCheck.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <malloc.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace peelfuzz
{
/// A failed check: what and the message (the driver saves the sequence).
struct Failure
{
  std::string What;
};

inline int TypeOf(const std::string& name)
{
  if (name == "uchar")
    return VTK_UNSIGNED_CHAR;
  if (name == "char")
    return VTK_SIGNED_CHAR;
  if (name == "short")
    return VTK_SHORT;
  if (name == "ushort")
    return VTK_UNSIGNED_SHORT;
  if (name == "int")
    return VTK_INT;
  if (name == "uint")
    return VTK_UNSIGNED_INT;
  if (name == "double")
    return VTK_DOUBLE;
  return VTK_FLOAT;
}

/// The phantom's structure on any grid: a shell of 50 around a core of 200
/// (halved for signed char).
inline double BallValue(const int ijk[3], const int dims[3])
{
  double r = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double c = 0.5 * (dims[a] - 1), h = std::max(0.5 * dims[a], 1.0);
    r += (ijk[a] - c) * (ijk[a] - c) / (h * h);
  }
  return r < 0.3 ? 200.0 : r < 0.9 ? 50.0 : 0.0;
}

/// An image: "phantom" (vtkPeelPhantomSource) or a ball of the named type,
/// with one defect (docs/RELIABILITY.md lists them).
inline vtkSmartPointer<vtkImageData> MakeImage(
  const std::string& type, int nx, int ny, int nz, double spacing, const std::string& defect)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (type == "phantom")
  {
    vtkNew<vtkPeelPhantomSource> phantom;
    phantom->SetDimensions(std::max(nx, 2), std::max(ny, 2), std::max(nz, 2));
    phantom->Update();
    image->DeepCopy(phantom->GetOutput());
    return image;
  }
  int dims[3] = { std::max(nx, 1), std::max(ny, 1), defect == "flat" ? 1 : std::max(nz, 1) };
  if (defect == "empty")
  {
    image->SetExtent(0, -1, 0, -1, 0, -1);
    return image;
  }
  image->SetDimensions(dims);
  image->SetSpacing(spacing, spacing, spacing);
  if (defect == "zerospacing")
    image->SetSpacing(spacing, spacing, 0.0);
  if (defect == "negspacing")
    image->SetSpacing(-spacing, spacing, spacing);
  if (defect == "hugespacing")
    image->SetSpacing(1e300, spacing, spacing);
  if (defect == "singulardirection")
    image->SetDirectionMatrix(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0);
  // Patient space, not defects: a turned and an oblique mirrored direction
  // with an origin, which every part must treat as their UserMatrix.
  if (defect == "turned")
  {
    image->SetDirectionMatrix(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    image->SetOrigin(5.0, -3.0, 2.0);
  }
  if (defect == "mirrored")
  {
    image->SetDirectionMatrix(0.6, 0.0, 0.8, 0.0, 1.0, 0.0, 0.8, 0.0, -0.6);
    image->SetOrigin(-4.0, 1.0, 7.0);
  }
  if (defect == "noscalars")
  {
    return image;
  }
  const int components = defect == "comp2" ? 2 : defect == "comp3" ? 3 : defect == "comp4" ? 4 : 1;
  vtkSmartPointer<vtkDataArray> values =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(TypeOf(type)));
  values->SetName("values");
  values->SetNumberOfComponents(components);
  const vtkIdType points = image->GetNumberOfPoints();
  const vtkIdType count = defect == "cellscalars" ? image->GetNumberOfCells()
    : defect == "toofew"                          ? points / 2
                                                  : points;
  values->SetNumberOfTuples(count);
  const double scale = TypeOf(type) == VTK_SIGNED_CHAR ? 0.5 : 1.0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const int ijk[3] = { static_cast<int>(i % dims[0]), static_cast<int>((i / dims[0]) % dims[1]),
      static_cast<int>(i / (static_cast<vtkIdType>(dims[0]) * dims[1])) };
    double v = scale * BallValue(ijk, dims);
    if (defect == "nanvalues" && i % 7 == 0)
    {
      v = i % 14 == 0 ? std::nan("") : HUGE_VAL;
    }
    for (int c = 0; c < components; ++c)
    {
      values->SetComponent(i, c, v);
    }
  }
  if (defect == "cellscalars")
    image->GetCellData()->SetScalars(values);
  else
    image->GetPointData()->SetScalars(values);
  return image;
}

/// The fuzzer's 2D transfer functions on a property: "phantom" and
/// "yaxis" the phantom's table, "edges" opaque white where the gradient is
/// in the table's top row only; any other kind leaves the table.
inline void Apply2DTable(vtkVolumeProperty* property, const std::string& kind)
{
  if (kind == "phantom" || kind == "yaxis")
  {
    const double range[2] = { 0.0, 255.0 };
    vtkPeelTransferFunctionPresets::ApplyPhantom2D(property, range);
  }
  else if (kind == "edges")
  {
    vtkNew<vtkImageData> table;
    table->SetDimensions(16, 8, 1);
    table->AllocateScalars(VTK_FLOAT, 4);
    table->GetPointData()->GetScalars()->Fill(0.0);
    for (int i = 0; i < 16; ++i)
    {
      const float white[4] = { 1.f, 1.f, 1.f, 1.f };
      vtkFloatArray::SafeDownCast(table->GetPointData()->GetScalars())
        ->SetTypedTuple(7 * 16 + i, white);
    }
    property->SetTransferFunction2D(table);
  }
}

/// A feature mask for an image: "good" (unsigned char labels, 1 in the
/// core, on its grid), "wronggrid", "float" labels, or "empty".
inline vtkSmartPointer<vtkImageData> MakeMask(vtkImageData* of, const std::string& kind)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  if (kind == "empty" || !of)
  {
    return mask;
  }
  int dims[3];
  of->GetDimensions(dims);
  if (kind == "wronggrid")
  {
    dims[0] += 3;
  }
  mask->SetDimensions(dims);
  mask->SetOrigin(of->GetOrigin());
  mask->SetSpacing(of->GetSpacing());
  mask->AllocateScalars(kind == "float" ? VTK_FLOAT : VTK_UNSIGNED_CHAR, 1);
  vtkDataArray* labels = mask->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    const int ijk[3] = { static_cast<int>(i % dims[0]), static_cast<int>((i / dims[0]) % dims[1]),
      static_cast<int>(i / (static_cast<vtkIdType>(dims[0]) * dims[1])) };
    labels->SetComponent(i, 0, BallValue(ijk, dims) > 100.0 ? (kind == "float" ? 1.5 : 1.0) : 0.0);
  }
  return mask;
}

/// The hash of everything an input's user owns: point and cell scalars and
/// the geometry.
inline uint64_t HashInput(vtkImageData* image)
{
  return peeltest::HashScalars(image) ^ peeltest::HashBytes(image->GetCellData()->GetScalars());
}

/// Captures VTK's messages (errors, warnings, text) as they come.
using CaptureWindow = peeltest::MessageCapture;

/// Empty when the window's float RGBA pixels are all finite, else why not.
inline std::string CheckPixels(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> rgba;
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgba, 0);
  if (rgba->GetNumberOfValues() != 4 * static_cast<vtkIdType>(size[0]) * size[1])
  {
    return "the window's pixels could not be read";
  }
  for (vtkIdType i = 0; i < rgba->GetNumberOfValues(); ++i)
  {
    if (!std::isfinite(rgba->GetValue(i)))
    {
      return "a non-finite pixel value";
    }
  }
  return std::string();
}

/// Heap bytes in use (malloc's own count over all arenas, small and mapped
/// chunks). Unlike the resident set it falls back when memory is freed, so
/// a fragmented heap or a high-water mark from one large sequence does not
/// read as growth.
inline double HeapBytesInUse()
{
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks) + static_cast<double>(info.hblkhd);
}
}

#endif
