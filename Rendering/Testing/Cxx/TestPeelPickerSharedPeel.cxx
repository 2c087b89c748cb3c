// One view-dependent peel shared by two peel mappers, each in its own window
// with its own camera. The peel's matrix is that of whichever window rendered
// last; a pick in window A must see the peel as A draws it, whichever window
// rendered last: the same position, normal and prop after rendering A as
// after rendering B.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCoordinate.h"
#include "vtkPeelPicker.h"

#include <cmath>
#include <string>

namespace
{
using peeltest::Check;

struct Pick
{
  bool Hit = false;
  bool Peeled = false;
  double Position[3] = { 0, 0, 0 };
};

Pick PickAt(vtkRenderer* renderer, const double display[2])
{
  vtkNew<vtkPeelPicker> picker;
  Pick pick;
  pick.Hit = picker->Pick(display[0], display[1], 0.0, renderer) != 0;
  pick.Peeled = picker->GetPeelPicked();
  picker->GetPickPosition(pick.Position);
  return pick;
}

double Distance(const Pick& a, const Pick& b)
{
  double d = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    d += (a.Position[i] - b.Position[i]) * (a.Position[i] - b.Position[i]);
  }
  return std::sqrt(d);
}
}

int TestPeelPickerSharedPeel(int, char*[])
{
  vtkSmartPointer<vtkPeelPhantomSource> phantom = peeltest::MakePhantom(48);
  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.6);
  peel->SetAngle(120.0);

  vtkNew<vtkPeelVolumeMapper> mapperA, mapperB;
  vtkSmartPointer<vtkVolume> volumeA, volumeB;
  vtkNew<vtkRenderer> rendererA, rendererB;
  vtkNew<vtkRenderWindow> windowA, windowB;
  vtkPeelVolumeMapper* mappers[2] = { mapperA, mapperB };
  vtkRenderer* renderers[2] = { rendererA, rendererB };
  vtkRenderWindow* windows[2] = { windowA, windowB };
  // Views from well apart azimuths, so that the peel's orientations differ.
  const double azimuths[2] = { 20.0, 130.0 };
  for (int i = 0; i < 2; ++i)
  {
    peeltest::ConfigureMapper(mappers[i], phantom);
    mappers[i]->SetPeel(peel);
    vtkSmartPointer<vtkVolume> volume = peeltest::MakeVolume(mappers[i]);
    (i == 0 ? volumeA : volumeB) = volume;
    renderers[i]->AddVolume(volume);
    peeltest::ConfigureWindow(windows[i], renderers[i], 160, 160);
    peeltest::LookAt(renderers[i], phantom, azimuths[i], 55.0);
  }

  // The display position of a point inside the opening, seen from A.
  double s[3];
  peel->GetSurfacePoint(s);
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  coordinate->SetValue(s[0], s[1], s[2] - 2.0);
  windowA->Render();
  const double* d = coordinate->GetComputedDoubleDisplayValue(rendererA);
  const double display[2] = { d[0], d[1] };

  const Pick alone = PickAt(rendererA, display);
  Check(alone.Hit && alone.Peeled, "the pick in A hits the peeled volume");
  windowB->Render();
  const Pick afterB = PickAt(rendererA, display);
  Check(afterB.Hit && afterB.Peeled, "the pick in A after B rendered hits the peeled volume");
  Check(Distance(alone, afterB) < 1e-9,
    "a pick in A is the same after B rendered (distance " +
      std::to_string(Distance(alone, afterB)) + ")");
  // And B's picks are B's after A rendered.
  windowB->Render();
  const Pick bAlone = PickAt(rendererB, display);
  windowA->Render();
  const Pick bAfterA = PickAt(rendererB, display);
  Check(bAlone.Hit == bAfterA.Hit && Distance(bAlone, bAfterA) < 1e-9,
    "a pick in B is the same after A rendered (distance " +
      std::to_string(Distance(bAlone, bAfterA)) + ")");
  return peeltest::Result();
}
