// Cropping under the peel: the mapper's cropping region (here the
// sub-volume left of a plane through the peel's opening) cuts the displayed
// volume, flap and opening included, as the stock ray caster cuts an
// unpeeled one. Cropping must hide everything right of the plane's screen
// line (nothing but background there), the peel must still open the
// cropped volume, and the image must match the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCoordinate.h"

int TestPeelVolumeMapperCropping(int argc, char* argv[])
{
  peeltest::Scene scene(peeltest::MakePhantom(96), 300, 300);
  const double direction[3] = { 0.0, -0.5, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
  vtkRenderWindow* window = scene.Window;
  // Straight from the front, so that the cropping plane x = cut is a
  // vertical screen line.
  peeltest::LookAt(scene.Renderer, scene.Phantom, 0.0, 25.0);
  double bounds[6];
  scene.Phantom->GetDensityOutput()->GetBounds(bounds);
  const double cut = 0.5 * (bounds[0] + bounds[1]) + 0.1 * (bounds[1] - bounds[0]);
  scene.Mapper->CroppingOn();
  scene.Mapper->SetCroppingRegionPlanes(
    bounds[0] - 1.0, cut, bounds[2] - 1.0, bounds[3] + 1.0, bounds[4] - 1.0, bounds[5] + 1.0);
  scene.Mapper->SetCroppingRegionFlagsToSubVolume();
  scene.Peel->SetAngle(0.0);
  auto closed = peeltest::Grab(window);
  scene.Peel->SetAngle(120.0);
  auto open = peeltest::Grab(window);

  // The plane's screen column: the projection of x = cut at the phantom's
  // nearest point (a perspective camera: the far side projects nearer the
  // centre, so the near side bounds the column).
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  double c[3], a[3];
  scene.Phantom->GetOuterEllipsoid(c, a);
  coordinate->SetValue(cut, c[1] - a[1], c[2]);
  const double column = coordinate->GetComputedDoubleDisplayValue(scene.Renderer)[0];
  auto* o = vtkUnsignedCharArray::SafeDownCast(open->GetPointData()->GetScalars());
  auto* k = vtkUnsignedCharArray::SafeDownCast(closed->GetPointData()->GetScalars());
  const unsigned char background[3] = { 26, 26, 38 };
  vtkIdType beyond = 0, opened = 0;
  for (int y = 0; y < 300; ++y)
  {
    for (int x = 0; x < 300; ++x)
    {
      const vtkIdType i = x + 300 * y;
      bool foreground = false, changed = false;
      for (int ch = 0; ch < 3; ++ch)
      {
        foreground = foreground || o->GetValue(3 * i + ch) != background[ch];
        changed = changed || std::abs(int(o->GetValue(3 * i + ch)) - k->GetValue(3 * i + ch)) > 16;
      }
      beyond += foreground && x > column + 2.0;
      opened += changed;
    }
  }
  std::cout << "plane's column " << column << ": " << beyond
            << " drawn pixels right of it; the peel "
            << "changes " << opened << " pixels\n";
  peeltest::Check(beyond == 0, "nothing is drawn beyond the cropping plane");
  peeltest::Check(opened > 2000, "the peel opens the cropped volume");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
