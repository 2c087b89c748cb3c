// Isosurface blending through the peel, lit, side by side: the phantom's
// surfaces at 100 (between fat and muscle, half opaque, skin-coloured) and
// 225 (inside the bone shell, opaque white), peeled open at 110 degrees;
// on the right the same peel with a peel transfer function that draws the
// flap's surfaces blue.
//  - at angle 0, the stock mapper's lit image up to rounding;
//  - open, the peel changes the image (where the surfaces lie in the
//    opening, against vtkPeelDeformFilter's output, is
//    TestPeelVolumeMapperParity's isosurface row); looked at: the cut
//    closes the surfaces it cuts, as a clipped solid (empty material
//    inside the volume has the empty value), the opening shows the bone's
//    cut face, the inner surfaces and the feature, and the flap carries
//    the outer surfaces aside;
//  - the flap's surfaces are drawn with the peel transfer function's
//    colour, and only where it is set;
//  - the image matches the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestPanels.h"

#include <string>

int TestPeelVolumeMapperIsosurface(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  peeltest::PeelPanel panels[2];
  vtkNew<vtkRenderWindow> window;
  peeltest::SetUpPanelPair(panels, window, phantom, vtkVolumeMapper::ISOSURFACE_BLEND,
    [](peeltest::PeelPanel& p) { peeltest::PhantomIsosurfaces(p.Property); });
  panels[1].Mapper->SetPeeledColor(peeltest::BlueFlap());

  // Angle 0: the stock mapper's lit isosurfaces (the left panel).
  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(0.0);
  }
  auto closed = peeltest::CheckClosedAgainstStock(window, panels[0], phantom);

  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(110.0);
  }
  auto open = peeltest::Grab(window);
  const peeltest::Changes changes =
    peeltest::CountChanges(peeltest::PanelOf(closed, 0, 2), peeltest::PanelOf(open, 0, 2));
  std::cout << "pixels the peel changes " << changes.Changed << "\n";
  peeltest::Check(changes.Changed > 1500, "the peel opens the surfaces");
  const int blueLeft = peeltest::CountBluePixels(open, 0, 2);
  const int blueRight = peeltest::CountBluePixels(open, 1, 2);
  std::cout << "blue pixels: without the peel transfer function " << blueLeft << ", with it "
            << blueRight << "\n";
  peeltest::Check(blueLeft == 0 && blueRight > 300,
    "the flap's surfaces, and only theirs, take the peel transfer function's colour");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
