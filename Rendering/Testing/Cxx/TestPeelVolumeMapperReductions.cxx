// Minimum and average intensity projections and additive blending through
// the peel, side by side (left to right), each on the phantom's upper half
// seen from above:
//  - minimum: the half inverted (255 - density), so that the bone shell is
//    the minimum on every ray that meets it and air the maximum; the
//    opening removes the shell there and the projection shows the
//    interior and the feature below it;
//  - average over the scalar range [20, 255] (air left out): the shell's
//    bright samples leave the opening's average;
//  - additive, on a black background: the opening adds less.
// Empty space takes no part in any of them, so in each the opening is
// darker than the same pixels without the peel, and the flap carries the
// shell's material aside (in the average it brightens the rays it lies on).
// The image must match the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestPanels.h"

#include "vtkExtractVOI.h"
#include "vtkImageShiftScale.h"

#include <string>

int TestPeelVolumeMapperReductions(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  vtkNew<vtkExtractVOI> upper;
  upper->SetInputConnection(phantom->GetOutputPort(0));
  upper->SetVOI(0, 95, 0, 95, 48, 95);
  vtkNew<vtkImageShiftScale> inverted; // 255 - density
  inverted->SetInputConnection(upper->GetOutputPort());
  inverted->SetShift(-255.0);
  inverted->SetScale(-1.0);

  const int modes[3] = { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND };
  const char* names[3] = { "minimum intensity", "average intensity", "additive" };
  peeltest::PeelPanel panels[3];
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(600, 200);
  const double direction[3] = { 0.0, -0.5, 1.0 };
  for (int i = 0; i < 3; ++i)
  {
    peeltest::PeelPanel& p = panels[i];
    p.SetUp(window,
      i == 0 ? static_cast<vtkAlgorithm*>(inverted.Get()) : static_cast<vtkAlgorithm*>(upper.Get()),
      modes[i], i, 3);
    p.Mapper->SetAverageIPScalarRange(20.0, 255.0);
    if (i == 0)
    {
      peeltest::InvertedPhantomColors(p.Property);
    }
    p.Renderer->SetBackground(i == 2 ? 0.0 : 0.1, i == 2 ? 0.0 : 0.1, i == 2 ? 0.0 : 0.15);
    peeltest::PlaceOnSurface(p.Peel, phantom, direction, 0.6);
    peeltest::LookAt(p.Renderer, phantom, 20.0, 60.0);
  }

  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(0.0);
  }
  auto closed = peeltest::Grab(window);
  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(120.0);
  }
  auto open = peeltest::Grab(window);

  for (int i = 0; i < 3; ++i)
  {
    auto before = peeltest::PanelOf(closed, i, 3);
    auto after = peeltest::PanelOf(open, i, 3);
    const peeltest::Changes changes = peeltest::CountChanges(before, after);
    const vtkIdType changed = changes.Changed, darker = changes.Darker;
    const vtkIdType brighter = changed - darker;
    std::cout << names[i] << ": pixels the peel changes " << changed << ", darker " << darker
              << ", brighter " << brighter << "\n";
    peeltest::Check(darker > 500,
      std::string(names[i]) + ": the opening shows what lies below the shell, darker");
    // The flap's shell material counts where it lies: in the average it
    // raises the rays it now lies on (under the minimum the shell was the
    // minimum there already; the sum is saturated).
    peeltest::Check(i == 1 ? brighter > 300 : brighter < 0.05 * changed,
      std::string(names[i]) + ": the flap takes part where it lies");
  }
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
