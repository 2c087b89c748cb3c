// Image error against frame time for every way vtkPeelVolumeMapper can
// sample a peel: template resolutions 16 to 256 with binary and
// smooth regions, the analytic mode, and the CPU object-space deformation
// rendered by the stock mapper, each at sample distances 2, 1, 0.5 and 0.25
// voxels, on peel scenes of the phantom and of Colin27.
//
// Usage: BenchPeelAccuracy [csv=peel_accuracy.csv] [pixels=200] [frames=3]
//                          [voxels=128] [colin27=/usr/share/mricron/templates/ch2.nii.gz]
//
// Pass "none" as colin27 to render the phantom scenes only. For each scene
// and configuration it writes one CSV row per sample distance:
// - the image error, as RMSE and max error over all RGB channels in 8-bit
//   units and PSNR, against two references: the analytic mode at 1/8 voxel
//   ("ref") and the CPU deformation (template 256^3 with smooth regions,
//   twice the input's resolution) rendered by the stock mapper at 1/8 voxel
//   ("cpu");
// - the error against the analytic mode at the same sample distance: the
//   template's own error, without the ray caster's;
// - the median frame time, and that time over the stock mapper's at the
//   same sample distance and over the stock mapper's at 1 voxel (the unit of
//   the report: VTK's default sample distance). Frames go round all
//   configurations in turn, so that drifts in machine load hit all.
// The stock mapper's own rows (no peel, errors against the stock mapper at
// 1/8 voxel) give the ray caster's sampling error by itself. Each scene's
// reference image is written next to the CSV (<csv stem>-<scene>.png). Needs an X
// display (run it under xvfb-run where there is none).
#include "PeelTestScene.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageReader.h"
#include "vtkPNGWriter.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelRepresentation.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Psnr(double rmse)
{
  return rmse > 0.0 ? 20.0 * std::log10(255.0 / rmse) : 99.0;
}

/// One peel scene: data, view, where the peel is clicked, and its shape.
struct SceneSpec
{
  const char* Name;
  bool Colin;     // Colin27 (MRI preset) or the phantom
  double Azimuth; // camera, degrees, as RenderPeel.py
  double Elevation;
  double PickX, PickY; // the click, as fractions of the window
  double Angle;        // peel angle, degrees
  double Size;         // scale of the thesis's half extents 0.6/0.5/0.6
  double Depth;        // cut depth, fraction of the volume's half size
};

enum Kind
{
  Stock,
  TemplateMode,
  AnalyticMode,
  Cpu
};

/// One configuration: its own mapper, volume and peel.
struct Configuration
{
  std::string Name;
  Kind Type;
  int Resolution; // template resolution (template and CPU configurations)
  bool Smooth;
  vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  vtkNew<vtkPeel> Peel;
  vtkNew<vtkPeelDeformFilter> Deform; // Cpu only
};

void CopyPlacement(vtkPeel* from, vtkPeel* to)
{
  to->SetSurfacePoint(from->GetSurfacePoint());
  to->SetNormal(from->GetNormal());
  to->SetHalfExtents(from->GetHalfExtents());
  to->SetDepth(from->GetDepth());
  to->SetAngle(from->GetAngle());
}

/// Camera on the data's centre from the given azimuth and elevation, as
/// RenderPeel.py sets it.
void LookAt(vtkRenderer* renderer, vtkImageData* data, double azimuth, double elevation)
{
  double c[3];
  data->GetCenter(c);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] - 1.0, c[2]);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();
}
}

int main(int argc, char* argv[])
{
  const std::string csvPath = argc > 1 ? argv[1] : "peel_accuracy.csv";
  const int pixels = argc > 2 ? std::max(64, std::atoi(argv[2])) : 200;
  const int frames = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const int voxels = argc > 4 ? std::max(16, std::atoi(argv[4])) : 128;
  const std::string colinPath = argc > 5 ? argv[5] : "/usr/share/mricron/templates/ch2.nii.gz";

  // The data: the phantom, and Colin27 where its file can be read.
  auto phantom = peeltest::MakePhantom(voxels);
  vtkSmartPointer<vtkImageData> colin;
  if (colinPath != "none")
  {
    vtkNew<vtkNIFTIImageReader> reader;
    if (reader->CanReadFile(colinPath.c_str()))
    {
      reader->SetFileName(colinPath.c_str());
      reader->Update();
      colin = reader->GetOutput();
    }
    else
    {
      std::fprintf(stderr, "Colin27 not readable at %s: phantom scenes only\n", colinPath.c_str());
    }
  }

  const SceneSpec scenes[] = {
    { "phantom-oblique", false, 25.0, 30.0, 0.5, 0.5, 110.0, 1.0, 0.4 },
    { "phantom-side", false, 100.0, 10.0, 0.55, 0.45, 60.0, 0.8, 0.3 },
    { "colin27-left", true, -90.0, 15.0, 0.5, 0.55, 100.0, 0.8, 0.25 },
    { "colin27-top", true, 20.0, 75.0, 0.5, 0.5, 150.0, 0.7, 0.2 },
  };
  const double distances[] = { 2.0, 1.0, 0.5, 0.25 };
  const double referenceDistance = 0.125;

  std::ofstream csv(csvPath);
  csv << "scene,configuration,mode,resolution,regions,sample_distance,median_ms,stock_ms,"
         "time_vs_stock_same_distance,time_vs_stock_1voxel,rmse_ref,max_ref,psnr_ref,rmse_cpu,"
         "max_cpu,psnr_cpu,rmse_analytic_same_distance,max_analytic_same_distance\n";

  for (const SceneSpec& spec : scenes)
  {
    vtkImageData* data = spec.Colin ? colin.Get() : phantom->GetOutput();
    if (!data)
    {
      continue;
    }
    vtkNew<vtkVolumeProperty> property;
    if (spec.Colin)
    {
      double range[2];
      data->GetScalarRange(range);
      vtkPeelTransferFunctionPresets::ApplyMRI(property, range[0], range[1]);
    }
    else
    {
      vtkPeelTransferFunctionPresets::ApplyPhantom(property);
    }
    double spacing[3];
    data->GetSpacing(spacing);
    const double voxel = std::min({ spacing[0], spacing[1], spacing[2] });
    double bounds[6];
    data->GetBounds(bounds);
    const double half =
      0.5 * std::min({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });

    // Configurations: stock, template 16..256 binary and smooth, analytic,
    // and the CPU deformation (64^3 binary, the thesis's) by the stock mapper.
    std::vector<std::unique_ptr<Configuration>> configs;
    auto add = [&](const std::string& name, Kind type, int resolution, bool smooth)
    {
      auto config = std::make_unique<Configuration>();
      config->Name = name;
      config->Type = type;
      config->Resolution = resolution;
      config->Smooth = smooth;
      if (type == TemplateMode || type == AnalyticMode)
      {
        auto mapper = vtkSmartPointer<vtkPeelVolumeMapper>::New();
        mapper->SetPeel(config->Peel);
        mapper->SetSmoothRegions(smooth);
        if (type == AnalyticMode)
        {
          mapper->SetSamplingModeToAnalytic();
        }
        config->Mapper = mapper;
      }
      else
      {
        config->Mapper = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
      }
      config->Peel->SetTemplateResolution(resolution, resolution, resolution);
      if (type == Cpu)
      {
        config->Peel->SetOrientationModeToFixed();
        config->Deform->SetInputData(data);
        config->Deform->SetPeel(config->Peel);
        config->Deform->SetScalarOpacity(property->GetScalarOpacity());
        config->Deform->SetSmoothRegions(smooth);
        config->Mapper->SetInputConnection(config->Deform->GetOutputPort());
      }
      else
      {
        config->Mapper->SetInputData(data);
      }
      config->Mapper->SetAutoAdjustSampleDistances(0);
      config->Volume = vtkSmartPointer<vtkVolume>::New();
      config->Volume->SetMapper(config->Mapper);
      config->Volume->SetProperty(property);
      configs.push_back(std::move(config));
    };
    add("stock (no peel)", Stock, 64, false);
    for (int resolution : { 16, 32, 64, 128, 256 })
    {
      add("template " + std::to_string(resolution) + " binary", TemplateMode, resolution, false);
      add("template " + std::to_string(resolution) + " smooth", TemplateMode, resolution, true);
    }
    add("analytic", AnalyticMode, 64, false);
    add("CPU 64 binary + stock", Cpu, 64, false);
    add("CPU reference", Cpu, 256, true); // rendered at 1/8 voxel only
    const size_t analyticIndex = configs.size() - 3;
    Configuration* analytic = configs[analyticIndex].get();
    Configuration* cpuReference = configs.back().get();
    cpuReference->Deform->SetSubdivision(2);
    const size_t timed = configs.size() - 1;

    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window;
    peeltest::ConfigureWindow(window, renderer, pixels, pixels);
    for (auto& config : configs)
    {
      renderer->AddVolume(config->Volume);
    }
    auto show = [&](const Configuration* shown)
    {
      for (auto& config : configs)
      {
        config->Volume->SetVisibility(config.get() == shown);
      }
    };
    auto setDistance = [&](double d)
    {
      for (auto& config : configs)
      {
        config->Mapper->SetSampleDistance(static_cast<float>(d * voxel));
      }
    };

    // Place the peel as a click would, on the unpeeled volume.
    show(configs[0].get());
    LookAt(renderer, data, spec.Azimuth, spec.Elevation);
    setDistance(1.0);
    window->Render();
    vtkNew<vtkPeel> placed;
    placed->SetHalfExtents(0.6 * spec.Size * half, 0.5 * spec.Size * half, 0.6 * spec.Size * half);
    placed->SetDepth(spec.Depth * half);
    placed->SetAngle(spec.Angle);
    vtkNew<vtkPeelRepresentation> placement;
    placement->SetRenderer(renderer);
    placement->SetVolume(configs[0]->Volume);
    placement->SetPeel(placed);
    placement->SetPickOpacityThreshold(0.3);
    if (!placement->PlaceAtDisplayPosition(
          static_cast<int>(spec.PickX * pixels), static_cast<int>(spec.PickY * pixels)))
    {
      std::fprintf(stderr, "%s: no surface under the click; scene skipped\n", spec.Name);
      continue;
    }
    for (auto& config : configs)
    {
      CopyPlacement(placed, config->Peel);
    }
    // The view-dependent matrix of this view, for the CPU deformations.
    show(analytic);
    window->Render();
    for (auto& config : configs)
    {
      if (config->Type == Cpu)
      {
        config->Peel->SetTemplateMatrix(analytic->Peel->GetTemplateMatrix());
      }
    }

    // References at 1/8 voxel.
    setDistance(referenceDistance);
    show(analytic);
    auto reference = peeltest::Grab(window);
    show(cpuReference);
    auto cpuImage = peeltest::Grab(window);
    show(configs[0].get());
    auto stockReference = peeltest::Grab(window);
    // The scene's reference image, for the report.
    const std::string stem = csvPath.substr(0, csvPath.rfind('.'));
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(reference);
    png->SetFileName((stem + "-" + spec.Name + ".png").c_str());
    png->Write();
    const peeltest::Difference refs = peeltest::Compare(reference, cpuImage);
    std::printf("%s: analytic vs CPU reference at 1/8 voxel: RMSE %.3f, max %d\n", spec.Name,
      refs.RMSE, refs.Max);

    double stockUnit = 0.0;
    struct Row
    {
      size_t Config;
      double Distance, Median;
      peeltest::Difference Ref, CpuRef, Same;
    };
    std::vector<Row> rows;
    std::vector<double> stockMedian;
    for (double d : distances)
    {
      setDistance(d);
      std::vector<vtkSmartPointer<vtkImageData>> images(timed);
      for (size_t c = 0; c < timed; ++c)
      {
        show(configs[c].get());
        window->Render(); // uploads and shader builds are not frame time
        images[c] = peeltest::Grab(window);
      }
      std::vector<std::vector<double>> times(timed);
      for (int f = 0; f < frames; ++f)
      {
        for (size_t c = 0; c < timed; ++c)
        {
          show(configs[c].get());
          const double start = vtkTimerLog::GetUniversalTime();
          window->Render();
          times[c].push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
        }
      }
      const double stock = Median(times[0]);
      stockMedian.push_back(stock);
      if (d == 1.0)
      {
        stockUnit = stock;
      }
      for (size_t c = 0; c < timed; ++c)
      {
        Row row;
        row.Config = c;
        row.Distance = d;
        row.Median = Median(times[c]);
        row.Ref = peeltest::Compare(images[c], c == 0 ? stockReference : reference);
        row.CpuRef = peeltest::Compare(images[c], c == 0 ? stockReference : cpuImage);
        // Against the analytic mode at the same distance: the template's
        // own error, without the ray caster's sampling error.
        row.Same = peeltest::Compare(images[c], c == 0 ? images[c] : images[analyticIndex]);
        rows.push_back(row);
      }
      std::printf("%s: sample distance %.2f done (stock %.1f ms)\n", spec.Name, d, stock);
      std::fflush(stdout);
    }
    for (const Row& row : rows)
    {
      const Configuration& config = *configs[row.Config];
      const size_t di =
        std::find(std::begin(distances), std::end(distances), row.Distance) - std::begin(distances);
      const char* mode = config.Type == Stock ? "stock"
        : config.Type == TemplateMode         ? "template"
        : config.Type == AnalyticMode         ? "analytic"
                                              : "cpu";
      char line[512];
      std::snprintf(line, sizeof(line),
        "%s,%s,%s,%d,%s,%g,%.2f,%.2f,%.3f,%.3f,%.3f,%d,%.2f,%.3f,%d,%.2f,%.3f,%d\n", spec.Name,
        config.Name.c_str(), mode,
        config.Type == TemplateMode || config.Type == Cpu ? config.Resolution : 0,
        config.Type == TemplateMode || config.Type == Cpu ? (config.Smooth ? "smooth" : "binary")
                                                          : "",
        row.Distance, row.Median, stockMedian[di], row.Median / stockMedian[di],
        row.Median / stockUnit, row.Ref.RMSE, row.Ref.Max, Psnr(row.Ref.RMSE), row.CpuRef.RMSE,
        row.CpuRef.Max, Psnr(row.CpuRef.RMSE), row.Same.RMSE, row.Same.Max);
      csv << line;
      std::fputs(line, stdout);
    }
    csv.flush();
  }
  std::printf("wrote %s\n", csvPath.c_str());
  return 0;
}
