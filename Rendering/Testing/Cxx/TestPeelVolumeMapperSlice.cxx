// Slice blending through the peel: the phantom sliced across the peel's
// axis (peeltest::PhantomSlice: every tissue opaque), closed on the left
// and open at 110 degrees on the right.
//  - at angle 0, the stock mapper's slice up to rounding;
//  - open, the slice shows the peeled field: nothing in the cut (the
//    background shows through the opening), and the flap's layers where it
//    crosses the plane;
//  - the image matches the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestPanels.h"

#include <string>

int TestPeelVolumeMapperSlice(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  peeltest::PeelPanel panels[2];
  vtkNew<vtkRenderWindow> window;
  peeltest::SetUpPanelPair(panels, window, phantom, vtkVolumeMapper::SLICE_BLEND,
    [&](peeltest::PeelPanel& p)
    {
      peeltest::PhantomSlice(p.Property, phantom->GetOutput());
      p.Renderer->SetBackground(0.1, 0.1, 0.15);
    });
  panels[0].Peel->SetAngle(0.0);
  panels[1].Peel->SetAngle(0.0);

  // Angle 0: the stock mapper's slice (the left panel).
  auto closed = peeltest::CheckClosedAgainstStock(window, panels[0], phantom);

  panels[1].Peel->SetAngle(110.0);
  auto open = peeltest::Grab(window);
  const unsigned char background[3] = { 26, 26, 38 };
  const vtkIdType before = peeltest::CountForeground(peeltest::PanelOf(closed, 1, 2), background);
  const vtkIdType after = peeltest::CountForeground(peeltest::PanelOf(open, 1, 2), background);
  const peeltest::Changes changes =
    peeltest::CountChanges(peeltest::PanelOf(closed, 1, 2), peeltest::PanelOf(open, 1, 2));
  std::cout << "slice pixels: closed " << before << ", open " << after << "; changed "
            << changes.Changed << "\n";
  peeltest::Check(before - after > 1000, "the opening shows the background through the cut");
  peeltest::Check(
    changes.Changed > before - after + 300, "the flap's layers cross the plane beside the opening");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
