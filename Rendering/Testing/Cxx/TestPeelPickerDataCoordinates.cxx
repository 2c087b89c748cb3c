// vtkPeelPicker::GetPickInDataCoordinates on a volume with a rotated,
// anisotropically scaled and moved prop matrix: the data point maps to the
// world pick position, the data normal is the world normal by the matrix's
// transpose, of unit length; a pick along a world segment (Pick3DPoint, as
// ParaView's server-side pick makes it) equals the display pick; with
// nothing picked it returns false and leaves its arguments as they were.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCamera.h"
#include "vtkCoordinate.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelPicker.h"
#include "vtkTransform.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
using peeltest::Check;

double Length(const double v[3])
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void CheckPick(vtkPeelPicker* picker, vtkVolume* volume, const std::string& what)
{
  double point[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 0 };
  const bool given = picker->GetPickInDataCoordinates(point, normal);
  Check(given, what + ": data coordinates given");
  if (!given)
  {
    return;
  }
  vtkMatrix4x4* m = volume->GetMatrix();
  const double data[4] = { point[0], point[1], point[2], 1.0 };
  double world[4];
  m->MultiplyPoint(data, world);
  const double* p = picker->GetPickPosition();
  double error = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    error = std::max(error, std::abs(world[i] / world[3] - p[i]));
  }
  Check(error < 1e-9,
    what + ": the data point maps to the world pick (error " + std::to_string(error) + ")");
  // M^T n, normalised, is the data normal.
  const double* n = picker->GetPickNormal();
  double expected[3];
  for (int r = 0; r < 3; ++r)
  {
    expected[r] =
      m->GetElement(0, r) * n[0] + m->GetElement(1, r) * n[1] + m->GetElement(2, r) * n[2];
  }
  const double cosine =
    (expected[0] * normal[0] + expected[1] * normal[1] + expected[2] * normal[2]) /
    Length(expected);
  Check(std::abs(Length(normal) - 1.0) < 1e-12 && cosine > 1.0 - 1e-12,
    what + ": the data normal is the world normal by the transpose (cosine " +
      std::to_string(cosine) + ")");
}
}

int TestPeelPickerDataCoordinates(int, char*[])
{
  vtkSmartPointer<vtkPeelPhantomSource> phantom = peeltest::MakePhantom(40);
  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.6);
  peel->SetAngle(120.0);
  vtkNew<vtkPeelVolumeMapper> mapper;
  peeltest::ConfigureMapper(mapper, phantom);
  mapper->SetPeel(peel);
  vtkSmartPointer<vtkVolume> volume = peeltest::MakeVolume(mapper);
  vtkNew<vtkTransform> transform;
  transform->Translate(10.0, -5.0, 3.0);
  transform->RotateWXYZ(30.0, 1.0, 1.0, 0.0);
  transform->Scale(1.5, 1.0, 0.8);
  volume->SetUserTransform(transform);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 160, 160);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35.0);
  renderer->ResetCameraClippingRange();
  window->Render();

  // Into the opening (peeled) and, with the peel off, the plain surface.
  double s[3];
  peel->GetSurfacePoint(s);
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  double sw[3];
  transform->TransformPoint(s, sw);
  coordinate->SetValue(sw);
  const double* d = coordinate->GetComputedDoubleDisplayValue(renderer);
  const double display[2] = { d[0], d[1] };
  vtkNew<vtkPeelPicker> picker;
  Check(picker->Pick(display[0], display[1], 0.0, renderer) && picker->GetPeelPicked(),
    "the display pick hits the peeled volume");
  CheckPick(picker, volume, "peeled pick");
  double first[3];
  picker->GetPickPosition(first);

  // The same ray as a world segment, near to far, homogeneous.
  double ends[2][4];
  for (int end = 0; end < 2; ++end)
  {
    renderer->SetDisplayPoint(display[0], display[1], end);
    renderer->DisplayToWorld();
    const double* w = renderer->GetWorldPoint();
    for (int i = 0; i < 3; ++i)
    {
      ends[end][i] = w[i] / w[3];
    }
    ends[end][3] = 1.0;
  }
  vtkNew<vtkPeelPicker> segment;
  Check(segment->Pick3DPoint(ends[0], ends[1], renderer) && segment->GetPeelPicked(),
    "the segment pick hits the peeled volume");
  const double* second = segment->GetPickPosition();
  const double apart = std::sqrt((first[0] - second[0]) * (first[0] - second[0]) +
    (first[1] - second[1]) * (first[1] - second[1]) +
    (first[2] - second[2]) * (first[2] - second[2]));
  Check(apart < 1e-6, "the segment pick is the display pick (" + std::to_string(apart) + " apart)");

  mapper->PeelEnabledOff();
  window->Render();
  Check(picker->Pick(display[0], display[1], 0.0, renderer) && !picker->GetPeelPicked(),
    "with the peel off the pick hits the plain volume");
  CheckPick(picker, volume, "plain pick");

  // Nothing under a corner: false, arguments untouched.
  Check(!picker->Pick(1.0, 1.0, 0.0, renderer), "nothing under the corner");
  double point[3] = { 7.0, 8.0, 9.0 }, normal[3] = { 1.0, 2.0, 3.0 };
  Check(!picker->GetPickInDataCoordinates(point, normal) && point[0] == 7.0 && point[2] == 9.0 &&
      normal[0] == 1.0 && normal[2] == 3.0,
    "without a pick: false, and the arguments as they were");
  return peeltest::Result();
}
