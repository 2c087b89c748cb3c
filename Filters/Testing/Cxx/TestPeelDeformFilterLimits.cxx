// vtkPeelDeformFilter's limits: MaximumNumberOfPoints bounds Subdivision
// and the template box's growth together and is checked before anything is
// allocated (an error that names the sizes, no output); the output grows
// with the box only as far as the flap, rigid or curling, carries the
// input, and no further however large the box, so a box is refused or
// accepted monotonically in its size; an allocation that fails within the
// limit is the filter's error and an empty output, not an abort; an empty
// input gets the filter's own message first, before any pipeline error.
#include "PeelMessageCapture.h"
#include "PeelTestCheck.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using peeltest::Check;

/// Every message of every object, in order (the filter's, its executive's,
/// VTK's arrays'), kept from the console.
using CaptureWindow = peeltest::MessageCapture;

bool Contains(const std::string& text, const std::string& what)
{
  return text.find(what) != std::string::npos;
}

vtkSmartPointer<vtkImageData> Volume(int nx, int ny, int nz)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (vtkIdType id = 0; id < values->GetNumberOfValues(); ++id)
  {
    values->SetValue(id, static_cast<float>(id % 13));
  }
  return image;
}

/// A fixed peel at 90 degrees: the box's axes those of the data, half
/// extents s, centre c.
void PlaceFixed(vtkPeel* peel, const double c[3], double s)
{
  vtkNew<vtkMatrix4x4> m;
  for (int i = 0; i < 3; ++i)
  {
    m->SetElement(i, i, s);
    m->SetElement(i, 3, c[i]);
  }
  peel->SetAngle(90.0);
  peel->SetTemplateMatrix(m);
  peel->SetOrientationModeToFixed();
  const double any[3] = { 0.0, 0.0, 1.0 };
  peel->UpdateTemplateMatrix(any);
}

/// The address space the process maps now, in bytes.
double MappedBytes()
{
  long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r"))
  {
    if (std::fscanf(f, "%ld", &pages) != 1)
    {
      pages = 0;
    }
    std::fclose(f);
  }
  return static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

/// Updates and returns the messages it gave.
std::vector<std::string> Run(CaptureWindow* window, vtkPeelDeformFilter* filter)
{
  window->Messages.clear();
  filter->Update();
  return window->Messages;
}

std::string All(const std::vector<std::string>& messages)
{
  std::string all;
  for (const std::string& m : messages)
  {
    all += m;
  }
  return all;
}

void PointLimit(CaptureWindow* window)
{
  // The size: a 384^3 input at Subdivision 8 would be 3065^3 =
  // 2.9e10 points (107 GiB of float). Refused from the pipeline information
  // alone (the input here has no scalars, so nothing of it is read) with
  // the sizes named, before any allocation.
  vtkNew<vtkImageData> large;
  large->SetExtent(0, 383, 0, 383, 0, 383);
  vtkNew<vtkPeelDeformFilter> filter;
  filter->SetInputData(large);
  filter->SetSubdivision(8);
  auto messages = Run(window, filter);
  std::string all = All(messages);
  Check(!messages.empty() && Contains(messages[0], "3065 x 3065 x 3065") &&
      Contains(messages[0], "MaximumNumberOfPoints (268435456)") &&
      Contains(messages[0], "Subdivision 8"),
    "384^3 at Subdivision 8: refused before allocating, with the sizes (" + all + ")");
  Check(!Contains(all, "Unable to allocate"), "384^3 at Subdivision 8: no allocation attempted");
  Check(filter->GetOutput()->GetNumberOfPoints() == 0, "384^3 at Subdivision 8: no output");

  // A real one: 21^3 at Subdivision 8 is 161^3 = 4173281 points.
  auto input = Volume(21, 21, 21);
  filter->SetInputData(input);
  filter->SetMaximumNumberOfPoints(1000000);
  messages = Run(window, filter);
  all = All(messages);
  Check(Contains(all, "161 x 161 x 161") && Contains(all, "MaximumNumberOfPoints (1000000)"),
    "21^3 at Subdivision 8 over the limit: refused (" + all + ")");
  Check(filter->GetOutput()->GetNumberOfPoints() == 0, "21^3 at Subdivision 8: no output");
  filter->SetMaximumNumberOfPoints(161 * 161 * 161);
  messages = Run(window, filter);
  Check(messages.empty() && filter->GetOutput()->GetNumberOfPoints() == 161 * 161 * 161,
    "21^3 at Subdivision 8 at the limit: accepted (" + All(messages) + ")");
  filter->SetSubdivision(4);
  filter->SetMaximumNumberOfPoints(1000000);
  messages = Run(window, filter);
  Check(messages.empty() && filter->GetOutput()->GetNumberOfPoints() == 81 * 81 * 81,
    "21^3 at Subdivision 4 within the limit: accepted (" + All(messages) + ")");

  // The input's own points are always allowed, whatever the limit; growth
  // beyond them is not.
  filter->SetSubdivision(1);
  filter->SetMaximumNumberOfPoints(0);
  Check(filter->GetMaximumNumberOfPoints() == 1, "the limit is clamped to [1, VTK_ID_MAX]");
  messages = Run(window, filter);
  Check(messages.empty() && filter->GetOutput()->GetNumberOfPoints() == 21 * 21 * 21,
    "the input's own points are always allowed (" + All(messages) + ")");
  vtkNew<vtkPeel> peel;
  const double corner[3] = { 18.0, 10.0, 18.0 };
  PlaceFixed(peel, corner, 6.0);
  filter->SetPeel(peel);
  messages = Run(window, filter);
  Check(Contains(All(messages), "grown to hold the template box") &&
      filter->GetOutput()->GetNumberOfPoints() == 0,
    "growth beyond the input's points is refused (" + All(messages) + ")");
}

std::string Box(double factor)
{
  std::ostringstream name;
  name << "box " << factor << " x input";
  return name.str();
}

void BoxSize(CaptureWindow* window, bool curl)
{
  // A flap, rigid or curling, carries the input's material only as far as
  // its motion takes the input: the output grows with the box up to that
  // reach and no further, so a box is refused or accepted monotonically in
  // its size (however large: 1e300). The limit lies between the output that
  // the flap can fill and the box of 2.6 times the input.
  const std::string kind = curl ? "curl " : "";
  auto input = Volume(21, 21, 21);
  vtkNew<vtkPeelDeformFilter> filter;
  filter->SetInputData(input);
  filter->SetEmptyValue(0.0);
  vtkNew<vtkPeel> peel;
  if (curl)
  {
    peel->SetTemplateTypeToCurl();
  }
  filter->SetPeel(peel);
  const double corner[3] = { 16.0, 10.0, 18.0 };
  const double half = 10.0; // the input's half size
  const std::vector<double> factors{ 1.0, 2.6, 10.0, 1e6, 1e300 };
  vtkIdType largest = 0, previous = 0;
  std::vector<vtkIdType> points;
  for (double factor : factors)
  {
    PlaceFixed(peel, corner, factor * half);
    filter->SetMaximumNumberOfPoints(VTK_ID_MAX);
    auto messages = Run(window, filter);
    const vtkIdType n = filter->GetOutput()->GetNumberOfPoints();
    std::cout << kind << Box(factor) << ": " << n << " points"
              << (messages.empty() ? "" : ", " + messages[0]) << "\n";
    points.push_back(n);
    Check(messages.empty() && n >= previous,
      kind + Box(factor) + ": accepted, no smaller than a smaller box's (" + All(messages) + ")");
    previous = n;
    largest = std::max(largest, n);
  }
  // 2.6 x: the box alone would be 53^3 points, more than the flap can fill.
  const vtkIdType limit = largest;
  Check(limit < 53 * 53 * 53, kind + "the flap fills less than the box of 2.6 x the input");
  for (size_t i = 0; i < points.size(); ++i)
  {
    const double factor = factors[i];
    PlaceFixed(peel, corner, factor * half);
    filter->SetMaximumNumberOfPoints(limit);
    auto messages = Run(window, filter);
    Check(messages.empty() && filter->GetOutput()->GetNumberOfPoints() == points[i],
      kind + Box(factor) + " within the flap's limit: accepted (" + All(messages) + ")");
  }
  // Below the flap's reach: refused from a size on, every larger box too.
  filter->SetMaximumNumberOfPoints(points[0]);
  bool refused = false;
  for (double factor : factors)
  {
    PlaceFixed(peel, corner, factor * half);
    auto messages = Run(window, filter);
    const bool now = !messages.empty();
    Check(!now || Contains(All(messages), "MaximumNumberOfPoints (" + std::to_string(points[0])),
      kind + Box(factor) + ": refused for its size (" + All(messages) + ")");
    Check(!refused || now, kind + Box(factor) + ": refused as a smaller one");
    refused = refused || now;
  }
  Check(refused == (largest > points[0]),
    kind + "boxes whose output outgrows the smallest's are refused at its limit");
}

void EmptyInput(CaptureWindow* window)
{
  // With an empty value the filter streams; an empty input must not reach
  // the update extent: the filter's message comes first, and after it only
  // the executive's report of the failed request.
  for (double emptyValue : { 0.0, std::nan("") })
  {
    vtkNew<vtkImageData> empty;
    vtkNew<vtkPeel> peel;
    const double centre[3] = { 1.0, 1.0, 1.0 };
    PlaceFixed(peel, centre, 2.0);
    vtkNew<vtkPeelDeformFilter> filter;
    filter->SetInputData(empty);
    filter->SetPeel(peel);
    filter->SetEmptyValue(emptyValue);
    auto messages = Run(window, filter);
    const std::string what =
      std::string("an empty input, EmptyValue ") + (std::isnan(emptyValue) ? "NaN" : "0") + ": ";
    Check(!messages.empty() && Contains(messages[0], "vtkPeelDeformFilter") &&
        Contains(messages[0], "The input is empty") && Contains(messages[0], "no point scalars"),
      what + "the filter's message first (" + All(messages) + ")");
    for (size_t i = 1; i < messages.size(); ++i)
    {
      Check(Contains(messages[i], "returned failure"),
        what + "no other pipeline error (" + messages[i] + ")");
    }
    Check(filter->GetOutput()->GetNumberOfPoints() == 0, what + "no output");
  }
}

void FailedAllocation(CaptureWindow* window)
{
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's allocator aborts when a mapping fails unless
  // allocator_may_return_null is set; the limit above is what keeps the
  // filter from asking.
  (void)window;
  std::cout << "failed allocation: not tried under AddressSanitizer\n";
#else
  // Within the limit (raised to the largest) but beyond the address space
  // the process may map: a 2 x 2 x 2^21 input at Subdivision 8 is
  // 9 x 9 x 16777209 = 1.36e9 points (5.06 GiB of float), and the address
  // space is capped at what the process maps now plus 2 GiB while it
  // updates, so the allocation fails whatever the machine's memory and
  // overcommit policy. VTK's release builds throw std::bad_alloc there (the
  // filter's catch), builds with VTK_DONT_THROW_BAD_ALLOC return failure
  // (the filter's check); the filter says so and gives an empty output.
  auto input = Volume(2, 2, 1 << 21);
  vtkNew<vtkPeelDeformFilter> filter;
  filter->SetInputData(input);
  filter->SetSubdivision(8);
  filter->SetMaximumNumberOfPoints(VTK_ID_MAX);
  struct rlimit saved;
  getrlimit(RLIMIT_AS, &saved);
  struct rlimit capped = saved;
  capped.rlim_cur = static_cast<rlim_t>(MappedBytes() + 2.0 * 1073741824.0);
  if (saved.rlim_cur != RLIM_INFINITY && saved.rlim_cur < capped.rlim_cur)
  {
    capped.rlim_cur = saved.rlim_cur;
  }
  Check(setrlimit(RLIMIT_AS, &capped) == 0, "the address space can be capped");
  auto messages = Run(window, filter);
  setrlimit(RLIMIT_AS, &saved);
  const std::string all = All(messages);
  Check(!messages.empty() && Contains(messages[0], "vtkPeelDeformFilter") &&
      Contains(messages[0], "Out of memory") && Contains(messages[0], "1.35895e+09 points") &&
      Contains(messages[0], "5.0625 GiB of float"),
    "a failed allocation: the filter's own error first (" + all + ")");
  for (size_t i = 1; i < messages.size(); ++i)
  {
    Check(Contains(messages[i], "returned failure"),
      "a failed allocation: no other error (" + messages[i] + ")");
  }
  Check(filter->GetOutput()->GetNumberOfPoints() == 0 &&
      filter->GetOutput()->GetPointData()->GetScalars() == nullptr,
    "a failed allocation: an empty output");
  // The filter works again afterwards.
  filter->RemoveAllPeels();
  filter->SetInputData(Volume(9, 9, 9));
  filter->SetSubdivision(1);
  messages = Run(window, filter);
  Check(messages.empty() && filter->GetOutput()->GetNumberOfPoints() == 9 * 9 * 9,
    "after a failed allocation the filter works again (" + All(messages) + ")");
#endif
}
}

int TestPeelDeformFilterLimits(int, char*[])
{
  // Every message is captured, none reaches the console or the logger.
  vtkNew<CaptureWindow> window;
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  PointLimit(window);
  BoxSize(window, false);
  BoxSize(window, true);
  EmptyInput(window);
  FailedAllocation(window);
  vtkOutputWindow::SetInstance(nullptr);
  return peeltest::Result();
}
