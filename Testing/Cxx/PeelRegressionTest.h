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
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-V") == 0)
    {
      baseline = argv[i + 1];
    }
  }
  if (baseline.empty())
  {
    return true; // no baseline asked for: nothing to compare
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(baseline.c_str()))
  {
    std::cerr << "FAILED: cannot read the baseline " << baseline << "\n";
    return false;
  }
  reader->SetFileName(baseline.c_str());
  reader->Update();
  const Difference d = Compare(Grab(window), reader->GetOutput());
  if (!d.Valid)
  {
    std::cerr << "FAILED: the baseline's size or format differs from the image (RGB)\n";
    return false;
  }
  const double rmse = d.RMSE;
  const double fraction = d.DiffFraction;
  std::cout << "pixels against the baseline: RMSE " << rmse << " (bound " << BaselineRMSE
            << "), max " << d.Max << ", differing " << 100.0 * fraction << "% (bound "
            << 100.0 * BaselineDiffering << "%)\n";
  if (!(rmse <= BaselineRMSE && fraction <= BaselineDiffering))
  {
    std::cerr << "FAILED: the image differs from the baseline beyond rounding\n";
    return false;
  }
  return true;
}
}

#endif
