// The failure counter every PeelAway C++ test uses: Check() reports a failed
// expectation and counts it; Result() is the test's exit code. HashScalars()
// fingerprints an image's scalars byte for byte, for "the input is not
// modified" checks.
#ifndef PeelTestCheck_h
#define PeelTestCheck_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

namespace peeltest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
}

/// FNV-1a over the bytes of an array (0 for none): NaN-safe and exact.
inline uint64_t HashBytes(vtkDataArray* a)
{
  uint64_t h = 1469598103934665603ull;
  if (!a)
  {
    return 0;
  }
  const auto* bytes = static_cast<const unsigned char*>(a->GetVoidPointer(0));
  const vtkIdType size = a->GetNumberOfValues() * a->GetDataTypeSize();
  for (vtkIdType i = 0; i < size; ++i)
  {
    h = (h ^ bytes[i]) * 1099511628211ull;
  }
  return h;
}

/// HashBytes of an image's point scalars, their array's address and the
/// image's geometry: a change of any of them changes the hash.
inline uint64_t HashScalars(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  uint64_t h = HashBytes(scalars) ^ reinterpret_cast<uintptr_t>(scalars);
  double geometry[6];
  image->GetOrigin(geometry);
  image->GetSpacing(geometry + 3);
  int extent[6];
  image->GetExtent(extent);
  for (double g : geometry)
  {
    h = (h ^ static_cast<uint64_t>(std::hash<double>()(g))) * 1099511628211ull;
  }
  for (int e : extent)
  {
    h = (h ^ static_cast<uint64_t>(e)) * 1099511628211ull;
  }
  return h;
}

inline int Result()
{
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

#endif
