// Image regression for PeelAway's tests: VTK's own comparison with the
// baseline (vtkTesting, thresholded error 0.05), and a pixel check on top.
//
// vtkTesting's image difference forgives every pixel that some neighbour's
// value comes close to, and per-pixel differences below its threshold, so
// it can score 0 for a real change of the cut surfaces (docs/ACCURACY.md,
// "Image-test bounds"). The pixel check therefore also bounds the
// RMSE (8-bit units, all RGB channels) and the fraction of pixels that
// differ at all. The same Mesa renders the same image, so the bounds only
// leave room for rounding.
#ifndef PeelRegressionTest_h
#define PeelRegressionTest_h

#include "PeelTestScene.h" // Grab, Compare

#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkTesting.h"

#include <cstring>
#include <iostream>
#include <string>

namespace peeltest
{
/// Largest RMSE (8-bit units) against the baseline.
constexpr double BaselineRMSE = 0.5;
/// Largest fraction of pixels that may differ from the baseline.
constexpr double BaselineDiffering = 0.01;

/**
 * vtkTesting's regression test of the window against the baseline named by
 * "-V" on the command line, and the pixel check. Returns whether both pass
 * (vtkTesting's DO_INTERACTOR counts as a pass).
 */
inline bool RegressionTest(vtkRenderWindow* window, int argc, char* argv[])
{
  const int vtkResult = vtkTesting::Test(argc, argv, window, 0.05);
  if (vtkResult == vtkTesting::FAILED)
  {
    return false;
  }
  std::string baseline;
  std::string temporary;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-V") == 0)
    {
      baseline = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "-T") == 0)
    {
      temporary = argv[i + 1];
    }
  }
  if (baseline.empty())
  {
    return true; // no baseline asked for: nothing to compare
  }
  // VTK's alternative baselines: name.png, then name_1.png, name_2.png, ...
  // up to the first that is missing (where the stock renderer's image
  // differs between VTK versions); the closest one is the one checked.
  const std::string stem =
    baseline.size() > 4 && baseline.compare(baseline.size() - 4, 4, ".png") == 0
    ? baseline.substr(0, baseline.size() - 4)
    : baseline;
  auto image = Grab(window);
  Difference d;
  std::string chosen;
  for (int alternative = 0;; ++alternative)
  {
    const std::string name =
      alternative == 0 ? baseline : stem + "_" + std::to_string(alternative) + ".png";
    vtkNew<vtkPNGReader> reader;
    if (!reader->CanReadFile(name.c_str()))
    {
      if (alternative == 0)
      {
        std::cerr << "FAILED: cannot read the baseline " << name << "\n";
        return false;
      }
      break;
    }
    reader->SetFileName(name.c_str());
    reader->Update();
    const Difference candidate = Compare(image, reader->GetOutput());
    if (candidate.Valid && (!d.Valid || candidate.RMSE < d.RMSE))
    {
      d = candidate;
      chosen = name;
    }
  }
  if (!d.Valid)
  {
    std::cerr << "FAILED: the baseline's size or format differs from the image (RGB)\n";
    return false;
  }
  const double rmse = d.RMSE;
  const double fraction = d.DiffFraction;
  std::cout << "pixels against the baseline " << chosen << ": RMSE " << rmse << " (bound "
            << BaselineRMSE << "), max " << d.Max << ", differing " << 100.0 * fraction
            << "% (bound " << 100.0 * BaselineDiffering << "%)\n";
  if (!(rmse <= BaselineRMSE && fraction <= BaselineDiffering))
  {
    std::cerr << "FAILED: the image differs from the baseline beyond rounding\n";
    if (!temporary.empty())
    {
      // As vtkTesting does when its own check fails: the image, to look at.
      const std::size_t slash = baseline.find_last_of('/');
      const std::string written =
        temporary + "/" + (slash == std::string::npos ? baseline : baseline.substr(slash + 1));
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(written.c_str());
      writer->SetInputData(image);
      writer->Write();
      std::cerr << "the image is in " << written << "\n";
    }
    return false;
  }
  return true;
}
}

#endif
