// An automatic peel on real data: Colin27 (Debian's mricron-data
// ch2.nii.gz) with the AAL atlas's left precentral gyrus, placed by
// vtkPeelFeaturePlacement from a left-front view and aligned with the
// region, which is drawn opaque green. Checked by the baseline image
// (PeelRegressionTest.h's bounds) and by the region's visibility measured as
// in PeelVisibility.h: at least 99% of its footprint shows (docs/ACCURACY.md
// has the measured share).
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelVisibility.h"

#include "vtkNIFTIImageReader.h"
#include "vtkPeelFeaturePlacement.h"

#include <cstdlib>
#include <string>

namespace
{
vtkSmartPointer<vtkImageData> Read(const std::string& path)
{
  vtkNew<vtkNIFTIImageReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}
}

int TestPeelFeaturePlacementColin27(int argc, char* argv[])
{
  using peeltest::Check;
  const char* folder = std::getenv("PEELAWAY_TEMPLATES");
  const std::string templates = folder ? folder : "/usr/share/mricron/templates";
  auto ch2 = Read(templates + "/ch2.nii.gz");
  auto aal = Read(templates + "/aal.nii.gz");
  if (!ch2 || !aal)
  {
    std::cerr << "FAILED: cannot read ch2.nii.gz and aal.nii.gz in " << templates
              << " (Debian's mricron-data; PEELAWAY_TEMPLATES names another folder)\n";
    return EXIT_FAILURE;
  }
  const int precentralL = 1;
  auto marked = peeltest::MakeMarkedVolume(ch2, aal, precentralL);

  vtkNew<vtkPeel> peel;
  peel->SetAngle(120.0);
  vtkNew<vtkPeelVolumeMapper> mapper;
  mapper->SetInputData(marked);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);
  mapper->SetPeel(peel);
  mapper->SetFeatureMask(aal);
  mapper->SetFeatureLabel(precentralL);
  mapper->SetAlignmentToFeature();
  vtkNew<vtkVolumeProperty> mri, shaded, flat, alone;
  vtkPeelTransferFunctionPresets::ApplyMRI(mri, 0.0, 255.0);
  peeltest::ApplyMarkedProperty(
    shaded, mri->GetRGBTransferFunction(0), mri->GetScalarOpacity(0), false);
  shaded->ShadeOn();
  shaded->SetInterpolationTypeToLinear();
  peeltest::ApplyMarkedProperty(
    flat, mri->GetRGBTransferFunction(0), mri->GetScalarOpacity(0), false);
  peeltest::ApplyMarkedProperty(
    alone, mri->GetRGBTransferFunction(0), mri->GetScalarOpacity(0), true);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(shaded);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> aloneMapper;
  aloneMapper->SetInputData(marked);
  aloneMapper->SetAutoAdjustSampleDistances(0);
  aloneMapper->SetSampleDistance(0.5);
  vtkNew<vtkVolume> aloneVolume;
  aloneVolume->SetMapper(aloneMapper);
  aloneVolume->SetProperty(alone);

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 300, 300);
  renderer->AddVolume(aloneVolume); // frames the head
  double c[3];
  ch2->GetCenter(c);
  peeltest::Orbit(renderer, c, -60.0, 25.0, 1.3);

  vtkNew<vtkPeelFeaturePlacement> placement;
  placement->SetFeatureMask(aal);
  placement->SetFeatureLabel(precentralL);
  placement->SetSurfaceImage(marked);
  placement->SetPeel(peel);
  placement->SetRenderer(renderer);
  placement->SetProp(volume);
  Check(placement->Update(), "the placement succeeds");
  std::cout << "placed in " << 1e3 * placement->GetLastPlacementTime() << " ms, "
            << placement->GetNumberOfFeatureHits() << " of " << placement->GetNumberOfRays()
            << " rays hit\n";

  // Visibility, unshaded: the region alone, then peeled.
  auto footprint = peeltest::Grab(window);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  volume->SetProperty(flat);
  const auto v = peeltest::MeasureVisibility(footprint, peeltest::Grab(window));
  std::cout << "visible: " << 100.0 * v.Fraction() << "% of " << v.Footprint
            << " footprint pixels, " << 100.0 * v.InteriorFraction() << "% of its interior\n";
  Check(v.Footprint > 1000, "the region has a footprint");
  Check(v.Fraction() >= 0.99, "at least 99% of the region is revealed");

  // The picture: shaded.
  volume->SetProperty(shaded);
  window->Render();
  Check(peeltest::RegressionTest(window, argc, argv), "the automatic peel matches the baseline");
  return peeltest::Result();
}
