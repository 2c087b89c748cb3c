// Scalars of several components through the peel, lit, side by side
// (PeelTestComponents.h): two independent components (the density and a
// label overlay that draws the feature yellow), luminance and alpha (the
// density's colours, opaque by label), and RGBA colour data; each peeled
// open at 110 degrees.
//  - at angle 0, each panel is the stock mapper's image up to rounding;
//  - open, the peel opens every panel, and through the overlay's opening
//    the feature shows yellow (every component is read where the sample's
//    value comes from; against vtkPeelDeformFilter's output are
//    TestPeelVolumeMapperParity's rows); looked at: the cut and the flap
//    are where the one-component peel puts them, the flap keeps each
//    scene's colours (the overlay's flap no yellow, RGBA's flap the data's
//    colours);
//  - the image matches the baseline;
//  - vtkPeelPicker picks what is drawn: above the opening, on its floor;
//  - bad input: a 2D transfer function on dependent components is one
//    clear error and the stock image, the inputs unmodified; a feature
//    mask of several components is refused with an error.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestComponents.h"
#include "PeelTestExtreme.h"
#include "PeelTestPanels.h"

#include "vtkCommand.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelPicker.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace
{
// Pixels of panel i of n that are clearly yellow (the overlay's feature).
int CountYellowPixels(vtkImageData* image, int i, int n)
{
  auto panel = peeltest::PanelOf(image, i, n);
  const auto* rgb = static_cast<unsigned char*>(panel->GetScalarPointer());
  int count = 0;
  for (vtkIdType p = 0; p < panel->GetNumberOfPoints(); ++p)
  {
    const unsigned char* c = rgb + 3 * p;
    count += (c[0] > 120 && c[1] > 100 && c[0] > c[2] + 70 && c[1] > c[2] + 60) ? 1 : 0;
  }
  return count;
}
}

int TestPeelVolumeMapperComponents(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(96);
  const peeltest::ComponentScene scenes[3] = { peeltest::LabelOverlay, peeltest::LuminanceAlpha,
    peeltest::RGBA };
  const char* const names[3] = { "two independent components", "luminance and alpha", "RGBA" };
  vtkSmartPointer<vtkImageAppendComponents> sources[3];
  peeltest::PeelPanel panels[3];
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(750, 250);
  vtkNew<vtkTest::ErrorObserver> errors;
  const double direction[3] = { 0.2, -0.6, 1.0 };
  for (int i = 0; i < 3; ++i)
  {
    sources[i] = peeltest::MakeComponents(phantom, scenes[i]);
    panels[i].SetUp(window, sources[i], vtkVolumeMapper::COMPOSITE_BLEND, i, 3);
    peeltest::ApplyComponents(panels[i].Property, scenes[i]);
    peeltest::PlaceOnSurface(panels[i].Peel, phantom, direction, 0.5);
    peeltest::LookAt(panels[i].Renderer, phantom, 15.0, 30.0);
    panels[i].Mapper->AddObserver(vtkCommand::ErrorEvent, errors);
    panels[i].Mapper->AddObserver(vtkCommand::WarningEvent, errors);
    panels[i].Peel->SetAngle(0.0);
  }

  auto closed = peeltest::Grab(window);
  for (int i = 0; i < 3; ++i)
  {
    auto stock = peeltest::GrabWithStockMapper(window, panels[i], sources[i]);
    const peeltest::Difference zero =
      peeltest::Compare(peeltest::PanelOf(closed, i, 3), peeltest::PanelOf(stock, i, 3));
    std::cout << names[i] << ": angle 0 against the stock mapper max " << zero.Max << "\n";
    peeltest::Check(zero.Valid && zero.Max <= 1,
      std::string(names[i]) + ": at angle 0, the stock image up to rounding");
  }

  for (peeltest::PeelPanel& p : panels)
  {
    p.Peel->SetAngle(110.0);
  }
  auto open = peeltest::Grab(window);
  for (int i = 0; i < 3; ++i)
  {
    const peeltest::Changes changes =
      peeltest::CountChanges(peeltest::PanelOf(closed, i, 3), peeltest::PanelOf(open, i, 3));
    std::cout << names[i] << ": pixels the peel changes " << changes.Changed << "\n";
    peeltest::Check(changes.Changed > 1500, std::string(names[i]) + ": the peel opens the volume");
  }
  const int yellowClosed = CountYellowPixels(closed, 0, 3);
  const int yellowOpen = CountYellowPixels(open, 0, 3);
  std::cout << "yellow pixels of the overlay: closed " << yellowClosed << ", open " << yellowOpen
            << "\n";
  peeltest::Check(yellowOpen > yellowClosed + 300, "the opening reveals the overlay's feature");
  peeltest::Check(!errors->GetError() && !errors->GetWarning(), "no error, no warning");
  peeltest::Check(peeltest::FinitePixels(window), "finite pixels");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");

  // vtkPeelPicker reads the components as they are drawn: above the middle
  // of the opening (template point (0.5, 0) at the surface's height) the
  // pick lands on its floor, a depth below where it lands closed.
  for (int i = 0; i < 3; ++i)
  {
    peeltest::PeelPanel& p = panels[i];
    double x[4], display[3];
    peeltest::OpeningPoint(p.Peel, p.Renderer, x, display);
    auto depth = [&]()
    {
      vtkNew<vtkPeelPicker> picker;
      if (!picker->Pick(display[0], display[1], 0.0, p.Renderer))
      {
        return -1.0;
      }
      const double* at = picker->GetPickPosition();
      return std::sqrt(vtkMath::Distance2BetweenPoints(at, x));
    };
    const double open = depth();
    p.Peel->SetAngle(0.0);
    window->Render();
    const double shut = depth();
    p.Peel->SetAngle(110.0);
    window->Render();
    std::cout << names[i] << ": pick " << open << " from the surface open, " << shut << " closed\n";
    peeltest::Check(shut >= 0.0 && open > shut + 0.5 * p.Peel->GetDepth(),
      std::string(names[i]) + ": the pick lands in the opening");
  }

  // A 2D transfer function on dependent components: one error, the stock
  // image, the property and the input unmodified.
  peeltest::PeelPanel& la = panels[1];
  double range[2] = { 0.0, 255.0 };
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(la.Property, range);
  la.Property->IndependentComponentsOff();
  const uint64_t tableHash = peeltest::HashScalars(la.Property->GetTransferFunction2D());
  const uint64_t inputHash = peeltest::HashScalars(sources[1]->GetOutput());
  auto refused = peeltest::Grab(window);
  peeltest::Check(errors->CheckErrorMessage("a 2D transfer function is set on 2 dependent "
                                            "components (IndependentComponentsOff)") == 0,
    "2D transfer function on dependent components: a clear error");
  window->Render();
  peeltest::Check(!errors->GetError(), "the error is not repeated every frame");
  auto stock = peeltest::GrabWithStockMapper(window, la, sources[1]);
  peeltest::Check(
    peeltest::Compare(peeltest::PanelOf(refused, 1, 3), peeltest::PanelOf(stock, 1, 3)).Max == 0,
    "2D transfer function on dependent components: the stock image");
  peeltest::Check(peeltest::HashScalars(la.Property->GetTransferFunction2D()) == tableHash &&
      peeltest::HashScalars(sources[1]->GetOutput()) == inputHash &&
      la.Property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D &&
      !la.Property->GetIndependentComponents(),
    "2D transfer function on dependent components: the inputs unmodified");
  errors->Clear();

  // A feature mask of several components against the overlay's input.
  panels[0].Mapper->SetFeatureMask(sources[0]->GetOutput());
  panels[0].Mapper->SetAlignmentToFeature();
  peeltest::Grab(window);
  peeltest::Check(errors->CheckErrorMessage("the feature mask has 2 components") == 0,
    "a feature mask of two components: a clear error");
  peeltest::Check(
    peeltest::FinitePixels(window), "a feature mask of two components: finite pixels");
  return peeltest::Result();
}
