// Features of interest: how much of a feature the automatic peel
// reveals, how large its box is, how long a placement takes, and what the
// feature-aligned and automatic peels cost against the stock ray caster.
//
// Usage: BenchPeelFeaturePlacement [part=all|visibility|time|frames]
//                                   [templates=/usr/share/mricron/templates]
//                                   [image folder: writes the visibility renders]
//
//  visibility: Colin27 (ch2) with AAL regions (a left-cortex region, a deep
//    structure, a medial temporal one), three views each: the fraction of
//    the region's footprint (its pixels rendered alone) that the peeled
//    render shows (PeelVisibility.h), feature- and axis-aligned, with both
//    centres; the box's volume relative to the region's bounding box.
//  time: placement time per view for the 181x217x181 atlas and for a 512^3
//    label image (the phantom's), the first placement (which computes the
//    feature's field and distance transform) apart.
//  frames: a 256^3 phantom at 512x512, shading on: the stock mapper, an
//    explore peel aligned with the inner feature, and automatic peels for a
//    small feature (the inner one) and a large one (the interior region),
//    medians of 21 interleaved frames, as ratios to the stock frame.
// Needs an X display (run it under xvfb-run where there is none).
#include "PeelTestScene.h"
#include "PeelVisibility.h"

#include "vtkImageAppend.h"
#include "vtkNIFTIImageReader.h"
#include "vtkPNGWriter.h"
#include "vtkPeelFeaturePlacement.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

vtkSmartPointer<vtkImageData> Read(const std::string& path)
{
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  return image;
}

/// Orbit the camera about the image's centre (PeelTestScene.h's Orbit).
void View(vtkRenderer* renderer, vtkImageData* image, double azimuth, double elevation)
{
  double c[3];
  image->GetCenter(c);
  peeltest::Orbit(renderer, c, azimuth, elevation, 1.2);
}

double BoxVolume(vtkPeel* peel)
{
  const double* s = peel->GetHalfExtents();
  return 8.0 * s[0] * s[1] * s[2];
}

double BoundsVolume(const double b[6])
{
  return (b[1] - b[0] + 1.0) * (b[3] - b[2] + 1.0) * (b[5] - b[4] + 1.0);
}

/// A scene to measure visibility in: the marked volume peeled, and alone.
struct VisibilityScene
{
  vtkNew<vtkPeel> Peel;
  vtkNew<vtkPeelVolumeMapper> Mapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> AloneMapper;
  vtkNew<vtkVolume> Volume, Alone;
  vtkNew<vtkVolumeProperty> Property, AloneProperty;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkPeelFeaturePlacement> Placement;

  VisibilityScene(vtkImageData* marked, vtkImageData* surface, vtkImageData* labels, int label,
    vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity)
  {
    this->Peel->SetAngle(120.0);
    for (vtkOpenGLGPUVolumeRayCastMapper* m :
      { static_cast<vtkOpenGLGPUVolumeRayCastMapper*>(this->Mapper), this->AloneMapper.Get() })
    {
      m->SetInputData(marked);
      m->SetAutoAdjustSampleDistances(0);
      m->SetSampleDistance(0.5);
    }
    this->Mapper->SetPeel(this->Peel);
    this->Mapper->SetFeatureMask(labels);
    this->Mapper->SetFeatureLabel(label);
    peeltest::ApplyMarkedProperty(this->Property, color, opacity, false);
    peeltest::ApplyMarkedProperty(this->AloneProperty, color, opacity, true);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Alone->SetMapper(this->AloneMapper);
    this->Alone->SetProperty(this->AloneProperty);
    peeltest::ConfigureWindow(this->Window, this->Renderer, 384, 384);
    this->Placement->SetFeatureMask(labels);
    this->Placement->SetFeatureLabel(label);
    this->Placement->SetSurfaceImage(surface);
    // The surface: where the rendered opacity starts (the default).
    this->Placement->SetPeel(this->Peel);
    this->Placement->SetRenderer(this->Renderer);
    this->Placement->SetProp(this->Volume);
  }

  vtkSmartPointer<vtkImageData> Render(vtkVolume* v)
  {
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(v);
    this->Renderer->ResetCameraClippingRange();
    return peeltest::Grab(this->Window);
  }
};

void VisibilityPart(const std::string& templates, const std::string& imageFolder)
{
  auto ch2 = Read(templates + "/ch2.nii.gz");
  auto aal = Read(templates + "/aal.nii.gz");
  vtkNew<vtkVolumeProperty> mri;
  vtkPeelTransferFunctionPresets::ApplyMRI(mri, 0.0, 255.0);
  struct Region
  {
    const char* Name;
    int Label;
  };
  const Region regions[] = { { "Precentral_L (left cortex)", 1 }, { "Thalamus_L (deep)", 77 },
    { "Hippocampus_R (medial temporal)", 38 } };
  const double views[3][2] = { { -90.0, 20.0 }, { 0.0, 20.0 }, { 90.0, 20.0 } };
  std::printf("\n## Visibility on Colin27 (AAL), 384x384, angle 120\n\n");
  std::printf("| region | view (az, el) | footprint px | visible, feature-aligned (interior) | "
              "visible, axis-aligned | visible, DT centre | without peel | box / feature bbox | "
              "box (DT) / bbox | placement ms |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Region& r : regions)
  {
    auto marked = peeltest::MakeMarkedVolume(ch2, aal, r.Label);
    VisibilityScene scene(
      marked, marked, aal, r.Label, mri->GetRGBTransferFunction(0), mri->GetScalarOpacity(0));
    double fb[6];
    scene.Placement->GetFeatureBounds(fb);
    for (const auto& v : views)
    {
      scene.Renderer->RemoveAllViewProps();
      scene.Renderer->AddVolume(scene.Alone); // frames the head, not the peel's reach
      View(scene.Renderer, ch2, v[0], v[1]);
      auto footprint = scene.Render(scene.Alone);
      scene.Mapper->PeelEnabledOff();
      const auto hidden = peeltest::MeasureVisibility(footprint, scene.Render(scene.Volume));
      scene.Mapper->PeelEnabledOn();
      std::vector<double> times;
      scene.Placement->SetCenterModeToDistanceTransform();
      scene.Placement->Update();
      const double dtBox = BoxVolume(scene.Peel);
      scene.Mapper->SetAlignmentToFeature();
      const auto dt = peeltest::MeasureVisibility(footprint, scene.Render(scene.Volume));
      scene.Placement->SetCenterModeToExtremes();
      for (int i = 0; i < 5; ++i)
      {
        scene.Placement->Update();
        times.push_back(scene.Placement->GetLastPlacementTime());
      }
      auto alignedImage = scene.Render(scene.Volume);
      const auto aligned = peeltest::MeasureVisibility(footprint, alignedImage);
      if (!imageFolder.empty())
      {
        // The region alone and the feature-aligned automatic peel, side by side.
        vtkNew<vtkImageAppend> pair;
        pair->AddInputData(footprint);
        pair->AddInputData(alignedImage);
        vtkNew<vtkPNGWriter> writer;
        writer->SetInputConnection(pair->GetOutputPort());
        writer->SetFileName((imageFolder + "/colin27-label" + std::to_string(r.Label) + "-az" +
          std::to_string(static_cast<int>(v[0])) + ".png")
                              .c_str());
        writer->Write();
      }
      scene.Mapper->SetAlignmentToAxis();
      const auto axis = peeltest::MeasureVisibility(footprint, scene.Render(scene.Volume));
      std::printf("| %s | (%g, %g) | %lld | %.2f%% (%.2f%%) | %.2f%% | %.2f%% | %.2f%% | %.1f | "
                  "%.1f | %.1f |\n",
        r.Name, v[0], v[1], static_cast<long long>(aligned.Footprint), 100.0 * aligned.Fraction(),
        100.0 * aligned.InteriorFraction(), 100.0 * axis.Fraction(), 100.0 * dt.Fraction(),
        100.0 * hidden.Fraction(), BoxVolume(scene.Peel) / BoundsVolume(fb),
        dtBox / BoundsVolume(fb), 1e3 * Median(times));
      std::fflush(stdout);
    }
  }
}

void TimePart(const std::string& templates)
{
  std::printf("\n## Placement time per view (median of 9 views; the first placement, which "
              "computes the field and the distance transform, apart)\n\n");
  std::printf("| label image | feature voxels | first placement ms | per view ms (median) | rays "
              "per view |\n|---|---|---|---|---|\n");
  auto ch2 = Read(templates + "/ch2.nii.gz");
  auto aal = Read(templates + "/aal.nii.gz");
  auto big = peeltest::MakePhantom(512);
  struct Case
  {
    const char* Name;
    vtkImageData* Labels;
    vtkImageData* Surface;
    int Label;
    double SurfaceValue;
  };
  const Case cases[] = { { "AAL 181x217x181, Precentral_L", aal, ch2, 1, 30.0 },
    { "AAL 181x217x181, Thalamus_L", aal, ch2, 77, 30.0 },
    { "phantom 512^3, inner feature", big->GetLabelOutput(), big->GetDensityOutput(),
      vtkPeelPhantomSource::Feature, 20.0 } };
  for (const Case& c : cases)
  {
    vtkNew<vtkPeel> peel;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window;
    peeltest::ConfigureWindow(window, renderer, 512, 512);
    vtkNew<vtkPeelFeaturePlacement> placement;
    placement->SetFeatureMask(c.Labels);
    placement->SetFeatureLabel(c.Label);
    placement->SetSurfaceImage(c.Surface);
    placement->SetSurfaceValue(c.SurfaceValue);
    placement->SetPeel(peel);
    placement->SetRenderer(renderer);
    // A volume in the renderer frames the camera (it is never rendered).
    vtkNew<vtkOpenGLGPUVolumeRayCastMapper> framing;
    framing->SetInputData(c.Surface);
    vtkNew<vtkVolume> framed;
    framed->SetMapper(framing);
    renderer->AddVolume(framed);
    View(renderer, c.Labels, 0.0, 20.0);
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    placement->Update();
    timer->StopTimer();
    const double first = timer->GetElapsedTime();
    std::vector<double> times;
    vtkIdType rays = 0;
    for (int v = 0; v < 9; ++v)
    {
      View(renderer, c.Labels, -120.0 + 30.0 * v, 20.0 - 5.0 * v);
      if (placement->Update())
      {
        times.push_back(placement->GetLastPlacementTime());
      }
      rays = std::max(rays, placement->GetNumberOfRays());
    }
    vtkNew<vtkPeelFeatureField> field;
    field->SetMask(c.Labels);
    field->SetLabel(c.Label);
    std::printf("| %s | %lld | %.1f | %.2f (%zu views) | up to %lld |\n", c.Name,
      static_cast<long long>(field->GetNumberOfFeatureVoxels()), 1e3 * first, 1e3 * Median(times),
      times.size(), static_cast<long long>(rays));
    std::fflush(stdout);
  }
}

void FramesPart()
{
  const int voxels = 256, frames = 21;
  auto phantom = peeltest::MakePhantom(voxels);
  vtkImageData* labels = phantom->GetLabelOutput();
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 512, 512);
  enum
  {
    Stock,
    Explore,
    Small,
    Large,
    Count
  };
  const char* names[Count] = { "stock mapper", "explore peel aligned with the inner feature",
    "automatic peel, inner feature (small), feature-aligned",
    "automatic peel, interior region (large), feature-aligned" };
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  vtkNew<vtkPeelVolumeMapper> mappers[3];
  vtkNew<vtkPeel> peels[3];
  vtkSmartPointer<vtkVolume> volumes[Count];
  peeltest::ConfigureMapper(stock, phantom);
  volumes[Stock] = peeltest::MakeVolume(stock);
  const int featureLabels[3] = { vtkPeelPhantomSource::Feature, vtkPeelPhantomSource::Feature,
    vtkPeelPhantomSource::Interior };
  for (int i = 0; i < 3; ++i)
  {
    peeltest::ConfigureMapper(mappers[i], phantom);
    mappers[i]->SetPeel(peels[i]);
    mappers[i]->SetFeatureMask(labels);
    mappers[i]->SetFeatureLabel(featureLabels[i]);
    mappers[i]->SetAlignmentToFeature();
    peels[i]->SetAngle(120.0);
    volumes[i + 1] = peeltest::MakeVolume(mappers[i]);
  }
  peeltest::PlaceOverFeature(peels[0], phantom);
  for (int m = 0; m < Count; ++m)
  {
    renderer->AddVolume(volumes[m]);
  }
  auto show = [&](int m)
  {
    for (int other = 0; other < Count; ++other)
    {
      volumes[other]->SetVisibility(other == m);
    }
  };
  show(Stock);
  peeltest::LookAt(renderer, phantom, 30.0, 30.0);
  vtkNew<vtkPeelFeaturePlacement> placements[2];
  for (int i = 0; i < 2; ++i)
  {
    placements[i]->SetFeatureMask(labels);
    placements[i]->SetFeatureLabel(featureLabels[i + 1]);
    placements[i]->SetSurfaceImage(phantom->GetDensityOutput());
    placements[i]->SetSurfaceValue(20.0);
    placements[i]->SetPeel(peels[i + 1]);
    placements[i]->SetRenderer(renderer);
    placements[i]->SetProp(volumes[i + 2]);
    placements[i]->Update();
  }
  for (int m = 0; m < Count; ++m)
  {
    show(m);
    window->Render();
    window->Render();
  }
  std::vector<double> times[Count];
  vtkNew<vtkTimerLog> timer;
  vtkCamera* camera = renderer->GetActiveCamera();
  for (int f = 0; f < frames; ++f)
  {
    camera->Azimuth(1.0);
    for (int m = 0; m < Count; ++m)
    {
      show(m);
      timer->StartTimer();
      if (m == Small || m == Large)
      {
        placements[m - Small]->Update(); // the view changed: placed again
      }
      window->Render();
      timer->StopTimer();
      times[m].push_back(timer->GetElapsedTime());
    }
  }
  std::printf("\n## Frame time, %d^3 phantom at 512x512, shading on, angle 120, medians of %d "
              "interleaved frames (automatic peels placed again every frame)\n\n| configuration | "
              "median ms | ratio to stock |\n|---|---|---|\n",
    voxels, frames);
  for (int m = 0; m < Count; ++m)
  {
    std::printf("| %s | %.1f | %.2f |\n", names[m], 1e3 * Median(times[m]),
      Median(times[m]) / Median(times[Stock]));
  }
}
}

int main(int argc, char* argv[])
{
  const std::string part = argc > 1 ? argv[1] : "all";
  const std::string templates = argc > 2 ? argv[2] : "/usr/share/mricron/templates";
  if (part == "all" || part == "visibility")
  {
    VisibilityPart(templates, argc > 3 ? argv[3] : "");
  }
  if (part == "all" || part == "time")
  {
    TimePart(templates);
  }
  if (part == "all" || part == "frames")
  {
    FramesPart();
  }
  return 0;
}
