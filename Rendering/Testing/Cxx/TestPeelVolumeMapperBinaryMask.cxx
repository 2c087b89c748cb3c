// The mapper's binary mask input through the peel: the phantom with the
// half beyond a plane through the peel's opening masked out (x above the
// phantom's centre plus a tenth of its x semi-axis), peeled at 110 degrees
// (left), beside the same peel without the mask (right). The mask is read
// where each sample's value comes from, so the flap keeps the mask of the
// material it carries: where the flap's material came from the masked
// half, the flap has a straight edge, and the opening shows the cut only
// on the unmasked side. The masked half is gone in both the volume and the
// flap: the masked image has fewer foreground pixels, and it must match the
// baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

int TestPeelVolumeMapperBinaryMask(int argc, char* argv[])
{
  auto phantom = peeltest::MakePhantom(64);
  vtkImageData* image = phantom->GetDensityOutput();
  double bounds[6];
  image->GetBounds(bounds);
  const double cut = 0.5 * (bounds[0] + bounds[1]) + 0.1 * 0.5 * (bounds[1] - bounds[0]);
  auto mask = peeltest::MaskBeyondX(image, cut);
  const uint64_t maskHash = peeltest::HashScalars(mask);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 200);
  vtkNew<vtkPeel> peels[2];
  vtkNew<vtkPeelVolumeMapper> mappers[2];
  vtkNew<vtkRenderer> renderers[2];
  const double direction[3] = { 0.2, -0.6, 1.0 };
  for (int i = 0; i < 2; ++i)
  {
    peeltest::ConfigureMapper(mappers[i], phantom);
    mappers[i]->SetPeel(peels[i]);
    peeltest::PlaceOnSurface(peels[i], phantom, direction, 0.5);
    peels[i]->SetAngle(110.0);
    auto volume = peeltest::MakeVolume(mappers[i]);
    renderers[i]->AddVolume(volume);
    renderers[i]->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    renderers[i]->SetBackground(0.1, 0.1, 0.15);
    window->AddRenderer(renderers[i]);
    peeltest::LookAt(renderers[i], phantom, 15.0, 30.0);
  }
  mappers[0]->SetMaskInput(mask);
  mappers[0]->SetMaskTypeToBinary();
  window->Render();

  // Foreground pixels of each half of the window.
  auto shot = peeltest::Grab(window);
  int dims[3];
  shot->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(shot->GetPointData()->GetScalars());
  vtkIdType foreground[2] = { 0, 0 };
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const vtkIdType i = x + static_cast<vtkIdType>(y) * dims[0];
      const bool lit = std::abs(rgb->GetValue(3 * i) - 26) +
          std::abs(rgb->GetValue(3 * i + 1) - 26) + std::abs(rgb->GetValue(3 * i + 2) - 38) >
        12;
      foreground[x < dims[0] / 2 ? 0 : 1] += lit;
    }
  }
  std::cout << "foreground pixels: masked " << foreground[0] << ", unmasked " << foreground[1]
            << "\n";
  peeltest::Check(foreground[0] > 1000 && foreground[0] < 0.8 * foreground[1],
    "the masked half is gone from the volume and the flap");
  peeltest::Check(peeltest::HashScalars(mask) == maskHash, "the mask is not modified");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
