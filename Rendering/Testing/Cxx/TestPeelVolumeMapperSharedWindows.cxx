// One vtkPeelVolumeMapper shared by two windows draws each window exactly
// as a mapper of its own would:
//  - two volumes (each with its own property) in two windows with different
//    cameras, rendered in alternation: every frame equals that window's
//    frame rendered by a mapper alone;
//  - one volume in two renderers of two windows, the same;
//  - the template is uploaded once per window, not on every switch, and
//    again in a window only when the peel changed (an angle).
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkPeelStack.h"
#include "vtkPiecewiseFunction.h"

#include <string>

namespace
{
using peeltest::Check;

struct View
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  View(vtkVolume* volume, vtkPeelPhantomSource* phantom, double azimuth, int width = 96)
  {
    peeltest::ConfigureWindow(this->Window, this->Renderer, width, 96);
    this->Renderer->AddVolume(volume);
    peeltest::LookAt(this->Renderer, phantom, azimuth, 30.0);
  }
};

// The frame a mapper of its own draws for a view's camera.
// The mapper's settings beyond the peels.
void Configure(vtkPeelVolumeMapper* mapper, vtkPeelPhantomSource* phantom, int variant)
{
  if (variant == 1)
  {
    vtkNew<vtkColorTransferFunction> color;
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkPeelTransferFunctionPresets::FillPhantomPeeled(color, opacity);
    mapper->SetPeeledColor(color);
    mapper->SetPeeledScalarOpacity(opacity);
    mapper->SetFeatureMask(phantom->GetLabelOutput());
    mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    mapper->SetAlignmentToFeature();
  }
  else if (variant == 2)
  {
    mapper->SetSamplingModeToAnalytic();
  }
}

// Drawn in one window for all references (each window is an X
// connection: the test keeps their number small).
vtkSmartPointer<vtkImageData> Alone(vtkPeelPhantomSource* phantom, vtkPeelStack* peels, View& view,
  int variant, vtkRenderWindow* window, vtkRenderer* renderer)
{
  vtkNew<vtkPeelVolumeMapper> mapper;
  peeltest::ConfigureMapper(mapper, phantom);
  Configure(mapper, phantom, variant);
  for (int i = 0; i < peels->GetNumberOfPeels(); ++i)
  {
    mapper->AddPeel(peels->GetPeel(i));
  }
  auto volume = peeltest::MakeVolume(mapper);
  int* size = view.Window->GetSize();
  window->SetSize(size[0], size[1]);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  renderer->SetActiveCamera(view.Renderer->GetActiveCamera());
  auto image = peeltest::Grab(window);
  renderer->RemoveAllViewProps();
  return image;
}

void CheckSame(vtkImageData* expected, vtkImageData* image, const std::string& what)
{
  const auto d = peeltest::Compare(expected, image);
  if (!(d.Valid && d.Max == 0))
  {
    std::cout << what << ": max " << d.Max << ", differing pixels " << 100.0 * d.DiffFraction
              << "%\n";
  }
  Check(d.Valid && d.Max == 0, what + ": the frame the window draws alone");
}
}

int TestPeelVolumeMapperSharedWindows(int, char*[])
{
  auto phantom = peeltest::MakePhantom(40);
  vtkNew<vtkPeel> peel;
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(peel, phantom, up, 0.4);
  peel->SetAngle(110.0);
  vtkNew<vtkPeel> second;
  const double side[3] = { -1.0, 0.2, 0.3 };
  peeltest::PlaceOnSurface(second, phantom, side, 0.3);
  second->SetAngle(90.0);

  vtkNew<vtkRenderer> referenceRenderer;
  vtkNew<vtkRenderWindow> reference;
  peeltest::ConfigureWindow(reference, referenceRenderer, 96, 96);

  // 0: the default peel; 1: a separate transfer function and feature
  // alignment; 2: the analytic mode with two peels.
  for (int variant = 0; variant < 3; ++variant)
  {
    const std::string v = "variant " + std::to_string(variant) + ", ";
    vtkNew<vtkPeelVolumeMapper> shared;
    peeltest::ConfigureMapper(shared, phantom);
    Configure(shared, phantom, variant);
    shared->SetPeel(peel);
    if (variant == 2)
    {
      shared->AddPeel(second);
    }
    vtkPeelStack* peels = shared->GetPeels();
    peel->SetAngle(110.0);

    // Two volumes on one mapper, in windows of different sizes.
    {
      auto first = peeltest::MakeVolume(shared);
      auto other = peeltest::MakeVolume(shared);
      View a(first, phantom, -40.0), b(other, phantom, 50.0, 120);
      auto expectedA = Alone(phantom, peels, a, variant, reference, referenceRenderer);
      auto expectedB = Alone(phantom, peels, b, variant, reference, referenceRenderer);
      const vtkIdType uploads = shared->GetNumberOfTemplateUploads();
      for (int frame = 0; frame < 3; ++frame)
      {
        const std::string n = std::to_string(frame);
        CheckSame(expectedA, peeltest::Grab(a.Window), v + "two volumes, window A, frame " + n);
        CheckSame(expectedB, peeltest::Grab(b.Window), v + "two volumes, window B, frame " + n);
      }
      const vtkIdType perWindow = variant == 2 ? 0 : 1;
      Check(shared->GetNumberOfTemplateUploads() == uploads + 2 * perWindow,
        v + "two volumes: the template uploaded once per window (" +
          std::to_string(shared->GetNumberOfTemplateUploads() - uploads) + ")");
      peel->SetAngle(80.0);
      expectedA = Alone(phantom, peels, a, variant, reference, referenceRenderer);
      expectedB = Alone(phantom, peels, b, variant, reference, referenceRenderer);
      const vtkIdType before = shared->GetNumberOfTemplateUploads();
      CheckSame(expectedA, peeltest::Grab(a.Window), v + "two volumes, new angle, window A");
      CheckSame(expectedB, peeltest::Grab(b.Window), v + "two volumes, new angle, window B");
      CheckSame(expectedA, peeltest::Grab(a.Window), v + "two volumes, new angle, window A again");
      Check(shared->GetNumberOfTemplateUploads() == before + 2 * perWindow,
        v + "a new angle: one upload per window");
      a.Window->Finalize();
      b.Window->Finalize();
    }

    // One volume in two renderers of two windows.
    {
      peel->SetAngle(130.0);
      auto volume = peeltest::MakeVolume(shared);
      View a(volume, phantom, 20.0), b(volume, phantom, 140.0, 120);
      auto expectedA = Alone(phantom, peels, a, variant, reference, referenceRenderer);
      auto expectedB = Alone(phantom, peels, b, variant, reference, referenceRenderer);
      for (int frame = 0; frame < 3; ++frame)
      {
        const std::string n = std::to_string(frame);
        CheckSame(expectedA, peeltest::Grab(a.Window), v + "one volume, window A, frame " + n);
        CheckSame(expectedB, peeltest::Grab(b.Window), v + "one volume, window B, frame " + n);
      }
      a.Window->Finalize();
      b.Window->Finalize();
    }
  }
  return peeltest::Result();
}
