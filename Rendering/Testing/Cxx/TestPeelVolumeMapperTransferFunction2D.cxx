// A 2D transfer function (scalar x gradient magnitude) through the peel,
// lit, side by side: the phantom preset as a table in which homogeneous
// tissue keeps a sixth of its opacity and boundaries all of it,
// brightened, peeled open at 110 degrees; on the right the same peel with
// a peel transfer function that draws the flap blue.
//  - at angle 0, the stock mapper's image up to rounding;
//  - open, the peel changes the image, and the table matters: the same
//    peel under the property's 1D functions differs (against
//    vtkPeelDeformFilter's output is TestPeelVolumeMapperParity's row);
//    looked at: the cut faces are boundaries of the peeled field, so they
//    are drawn opaque and bright as the phantom's own surfaces, and the
//    homogeneous tissue behind them fades;
//  - the flap is drawn with the peel transfer function's colour, and only
//    where it is set;
//  - the image matches the baseline;
//  - under isosurface, slice, maximum, minimum, average and additive
//    blending with the same table: the stock image at angle 0; open,
//    finite pixels, and the isosurfaces, the slice and the average change.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestExtreme.h"
#include "PeelTestPanels.h"

#include "vtkPeelTransferFunctionPresets.h"

#include <string>

int TestPeelVolumeMapperTransferFunction2D(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  phantom->Update();
  double range[2];
  phantom->GetOutput()->GetScalarRange(range);
  peeltest::PeelPanel panels[2];
  vtkNew<vtkRenderWindow> window;
  peeltest::SetUpPanelPair(panels, window, phantom, vtkVolumeMapper::COMPOSITE_BLEND,
    [&](peeltest::PeelPanel& p)
    { vtkPeelTransferFunctionPresets::ApplyPhantom2D(p.Property, range); });
  panels[1].Mapper->SetPeeledColor(peeltest::BlueFlap());

  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(0.0);
  }
  auto closed = peeltest::CheckClosedAgainstStock(window, panels[0], phantom);

  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(110.0);
  }
  // The same open peel under the property's 1D functions (the preset's).
  panels[0].Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  auto open1D = peeltest::Grab(window);
  panels[0].Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  auto open = peeltest::Grab(window);
  const peeltest::Changes changes =
    peeltest::CountChanges(peeltest::PanelOf(closed, 0, 2), peeltest::PanelOf(open, 0, 2));
  std::cout << "pixels the peel changes " << changes.Changed << "\n";
  peeltest::Check(changes.Changed > 1500, "the peel opens the volume");
  const peeltest::Difference table =
    peeltest::Compare(peeltest::PanelOf(open1D, 0, 2), peeltest::PanelOf(open, 0, 2));
  std::cout << "the open peel under the 1D functions: " << 100.0 * table.DiffFraction
            << "% of the pixels differ, RMSE " << table.RMSE << "\n";
  peeltest::Check(table.Valid && table.DiffFraction > 0.1, "the 2D table changes the image");
  const int blueLeft = peeltest::CountBluePixels(open, 0, 2);
  const int blueRight = peeltest::CountBluePixels(open, 1, 2);
  std::cout << "blue pixels: without the peel transfer function " << blueLeft << ", with it "
            << blueRight << "\n";
  peeltest::Check(blueLeft == 0 && blueRight > 300,
    "the flap, and only it, takes the peel transfer function's colour");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");

  // The other blend modes read the same table at the peeled field's
  // gradient (the reductions through their opacity: average and additive
  // weigh by it; maximum and minimum ignore it): the stock image at angle
  // 0, and the peel opens the volume.
  peeltest::PhantomIsosurfaces(panels[0].Property);
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(panels[0].Property, range);
  peeltest::PhantomSlice(panels[0].Property, phantom->GetOutput());
  const int modes[] = { vtkVolumeMapper::ISOSURFACE_BLEND, vtkVolumeMapper::SLICE_BLEND,
    vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, vtkVolumeMapper::MINIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND };
  for (int mode : modes)
  {
    const std::string what = std::string("blend mode ") + std::to_string(mode);
    panels[0].Mapper->SetBlendMode(mode);
    for (peeltest::PeelPanel& p : panels)
    {
      p.Peel->SetAngle(0.0);
    }
    auto modeClosed = peeltest::PanelOf(peeltest::Grab(window), 0, 2);
    auto modeStock =
      peeltest::PanelOf(peeltest::GrabWithStockMapper(window, panels[0], phantom), 0, 2);
    const peeltest::Difference modeZero = peeltest::Compare(modeClosed, modeStock);
    for (peeltest::PeelPanel& p : panels)
    {
      p.Peel->SetAngle(110.0);
    }
    auto modeOpen = peeltest::PanelOf(peeltest::Grab(window), 0, 2);
    const peeltest::Difference opened = peeltest::Compare(modeClosed, modeOpen);
    std::cout << what << ": angle 0 against the stock mapper max " << modeZero.Max << "; open, "
              << 100.0 * opened.DiffFraction << "% of the pixels change\n";
    peeltest::Check(modeZero.Valid && modeZero.Max <= 1, what + ": at angle 0, the stock image");
    // Projections of the whole phantom see little of an opening: the
    // maximum and minimum the bone shell and the air behind it, the sum
    // saturates (TestPeelVolumeMapperReductions peels its upper half).
    const bool projection = mode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      mode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND || mode == vtkVolumeMapper::ADDITIVE_BLEND;
    peeltest::Check(projection || (opened.Valid && opened.DiffFraction > 0.01),
      what + ": the peel opens the volume");
    peeltest::Check(peeltest::FinitePixels(window), what + ": finite pixels");
  }
  return peeltest::Result();
}
