// The shader against its CPU twin, sample by sample: the sampling rules of
// Rendering/glsl/vtkPeelSampling.glsl and of Filters/vtkPeelSamplingRules.h
// are written twice (iterative there, recursive here), so this test reads
// what the shader decided for single samples and evaluates the C++ rules at
// the same points.
//
// The shader's test-only PEEL_DEBUG_SAMPLES output (a user replacement
// defines it; custom uniforms select what is written) makes each pixel's
// colour one quantity of one template-aware sample of its ray, the n-th
// whose point lies in a template box, as exact bytes: its stage and region
// and where its value came from (direct, displaced, empty), its point in
// texture coordinates, and where its descent ended (the point read, or found
// empty), 24-bit fixed point. The C++ rules run at that point
// (vtkPeelMath::SamplePeeledStack with a SampleTrace) and must give:
//  - the same stage, region and source, exactly, wherever the C++ decision
//    is the same at the point moved by Epsilon voxels along each axis (the
//    shader decides in float, these rules in double: a point within
//    rounding of a decision boundary may fall either way; those are counted
//    and must stay few; feature decisions likewise within FeatureMargin of
//    the feature's surface);
//  - the same end point within PositionTolerance voxels.
// Cases: one peel (smooth and binary regions), two peels, feature-aligned
// peels (each way the feature decides a region must be met) and a curling
// peel; the first and later box samples of each ray. Without the user's
// definition the shader holds no debug code.
#include "PeelShaderRecorder.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCommand.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPeelStack.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProperty.h"
#include "vtkUniforms.h"

#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
using peeltest::Check;
using peeltest::PlaceOnFloor;

// Decisions within this distance (voxels) of a boundary are not compared.
const double Epsilon = 0.02;
// Nor feature decisions within one step of the feature field's 8-bit code
// (voxels): the GL allows a rasteriser to filter 8-bit textures at 8-bit
// precision (llvmpipe does), so the shader's distance may be that far off.
const double FeatureMargin = 1.0 / 16.0;
// End points agree to this (voxels).
const double PositionTolerance = 1e-3;

/// What the shader wrote for one pixel.
struct GpuSample
{
  int Region = -1, Source = -1, Stage = -1; // -1: no sample
  glm::dvec3 Point = glm::dvec3(0.0), End = glm::dvec3(0.0);
};

/// The 24-bit fixed point of the debug output back to a coordinate.
double Decode(const unsigned char* rgb)
{
  const double n = rgb[0] * 65536.0 + rgb[1] * 256.0 + rgb[2];
  return n / 16777215.0 * 3.0 - 1.0;
}

/**
 * Renders the debug quantities of the index-th box sample of each ray;
 * samples[pixel] gets them. Returns false where a pixel holds a colour the
 * debug output cannot write.
 */
bool ReadSamples(peeltest::Scene& scene, int index, std::vector<GpuSample>& samples)
{
  vtkUniforms* uniforms = scene.Volume->GetShaderProperty()->GetFragmentCustomUniforms();
  uniforms->SetUniformi("in_debugSampleIndex", index);
  std::array<vtkSmartPointer<vtkImageData>, 7> images;
  for (int q = 0; q < 7; ++q)
  {
    uniforms->SetUniformi("in_debugSampleQuantity", q);
    images[q] = peeltest::Grab(scene.Window);
  }
  auto bytes = [&](int q, vtkIdType pixel)
  {
    auto* a = vtkUnsignedCharArray::SafeDownCast(images[q]->GetPointData()->GetScalars());
    return a->GetPointer(3 * pixel);
  };
  const vtkIdType pixels = images[0]->GetNumberOfPoints();
  samples.assign(pixels, GpuSample());
  bool valid = true;
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    const unsigned char* codes = bytes(0, i);
    const bool none = codes[0] == 255 && codes[1] == 255 && codes[2] == 255;
    const bool background = codes[0] == 0 && codes[1] == 0 && codes[2] == 0;
    if (none || background)
    {
      continue;
    }
    GpuSample& s = samples[i];
    s.Region = codes[0] - 1;
    s.Source = codes[1] - 1;
    s.Stage = codes[2] - 1;
    valid =
      valid && s.Region >= 0 && s.Region <= 3 && s.Source >= 0 && s.Source <= 2 && s.Stage >= 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      s.Point[axis] = Decode(bytes(1 + axis, i));
      s.End[axis] = Decode(bytes(4 + axis, i));
    }
  }
  return valid;
}

/// The CPU rules of a scene as its mapper draws them.
struct CpuRules
{
  std::vector<vtkPeelMath::PeelStage> Stages;
  vtkPeelImageInterpolator::Interpolator<vtkPeelImageInterpolator::ArrayComponent> Volume;
  vtkPeelImageInterpolator::FeatureDistance Feature;
  bool Aligned = false;
  bool Smooth = true;
  double Empty = 0.0;
  vtkPiecewiseFunction* Opacity = nullptr;
  glm::dvec3 Dimensions = glm::dvec3(1.0);

  explicit CpuRules(peeltest::Scene& scene)
  {
    vtkPeelVolumeMapper* mapper = scene.Mapper;
    vtkImageData* data = scene.Phantom->GetOutput();
    this->Stages = mapper->GetPeels()->GetStages();
    this->Volume.Data.Array = data->GetPointData()->GetScalars();
    this->Volume.SetGeometry(data);
    int dims[3];
    data->GetDimensions(dims);
    this->Dimensions = glm::dvec3(dims[0], dims[1], dims[2]);
    this->Empty = std::isnan(mapper->GetEmptyValue()) ? this->Volume.Data.Array->GetRange(0)[0]
                                                      : mapper->GetEmptyValue();
    this->Smooth =
      mapper->GetSmoothRegions() || mapper->GetSamplingMode() == vtkPeelVolumeMapper::Analytic;
    this->Opacity = scene.Volume->GetProperty()->GetScalarOpacity(0);
    this->Aligned = mapper->GetAlignment() == vtkPeelFeatureField::Feature;
    if (this->Aligned)
    {
      vtkImageData* f = mapper->GetFeatureField()->GetField();
      this->Feature.Field.SetGeometry(f);
      this->Feature.Field.Data.Values =
        vtkUnsignedCharArray::SafeDownCast(f->GetPointData()->GetScalars())->GetPointer(0);
    }
  }

  // Texture coordinates (point i at (i + 0.5) / n, as the ray caster's
  // volume texture) <-> data space.
  glm::dvec3 ToData(const glm::dvec3& t) const
  {
    return this->Volume.Origin + this->Volume.Spacing * (t * this->Dimensions - 0.5);
  }
  glm::dvec3 ToVoxels(const glm::dvec3& t) const { return t * this->Dimensions; }

  struct Decision
  {
    int Stage, Region, Source;
    glm::dvec3 End; // data space
    bool operator==(const Decision& o) const
    {
      return this->Stage == o.Stage && this->Region == o.Region && this->Source == o.Source;
    }
  };

  /// The feature's distance moved by Offset voxels.
  struct OffsetFeature
  {
    const vtkPeelImageInterpolator::FeatureDistance* Distance;
    double Offset;
    double operator()(const glm::dvec3& q) const { return (*this->Distance)(q) + this->Offset; }
  };

  Decision Evaluate(const glm::dvec3& p, bool aligned, double featureOffset = 0.0) const
  {
    auto visible = [&](double v) { return this->Opacity->GetValue(v) > 0.0; };
    const int count = static_cast<int>(this->Stages.size());
    vtkPeelMath::SampleSource source;
    vtkPeelMath::SampleTrace trace;
    if (aligned)
    {
      vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, this->Empty, this->Volume,
        visible, &source, this->Smooth, OffsetFeature{ &this->Feature, featureOffset }, &trace);
    }
    else
    {
      vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, this->Empty, this->Volume,
        visible, &source, this->Smooth, vtkPeelMath::NoFeature(), &trace);
    }
    return { trace.Stage, trace.Region, static_cast<int>(source), trace.Position };
  }
  Decision Evaluate(const glm::dvec3& p) const { return this->Evaluate(p, this->Aligned); }
};

/// What the samples compared in a scene covered.
struct Coverage
{
  std::map<int, int> Regions; // region: samples
  std::map<int, int> Stages;  // stage: samples
  std::map<int, int> Kinds;   // 10 * region + source: samples
  // Samples whose region the feature changed: 100 (the point in the
  // feature) or 200 (its source in it) + 10 * region without it + region
  // with it.
  std::map<int, int> FeatureDecided;
};

/**
 * Compares the shader's samples of a scene with the CPU rules, for the
 * box samples of each ray given by indices (0: the first); returns what
 * they covered.
 */
Coverage CompareScene(peeltest::Scene& scene, const std::string& name,
  std::initializer_list<int> indices = { 0, 8, 24 })
{
  Coverage coverage;
  scene.Window->Render(); // orients the peels for the view
  const CpuRules rules(scene);
  Check(!rules.Stages.empty(), name + ": the peels are drawn");
  for (int index : indices)
  {
    std::vector<GpuSample> gpu;
    const std::string what = name + ", box sample " + std::to_string(index);
    Check(ReadSamples(scene, index, gpu), what + ": the debug output holds only its codes");
    int compared = 0, nearBoundary = 0, differ = 0, positions = 0;
    std::map<int, int> seen; // 100 stage + 10 region + source
    double worst = 0.0;
    for (const GpuSample& s : gpu)
    {
      if (s.Region < 0)
      {
        continue;
      }
      const glm::dvec3 p = rules.ToData(s.Point);
      const CpuRules::Decision cpu = rules.Evaluate(p);
      // Whether the CPU decides the same a little way off along each axis.
      bool stable = true;
      for (int axis = 0; axis < 3 && stable; ++axis)
      {
        for (double sign : { -1.0, 1.0 })
        {
          glm::dvec3 q = s.Point;
          q[axis] += sign * Epsilon / rules.Dimensions[axis];
          stable = stable && rules.Evaluate(rules.ToData(q)) == cpu;
        }
      }
      for (double offset : { -FeatureMargin, FeatureMargin })
      {
        stable = stable && (!rules.Aligned || rules.Evaluate(p, true, offset) == cpu);
      }
      if (!stable)
      {
        ++nearBoundary;
        continue;
      }
      ++compared;
      const CpuRules::Decision shader = { s.Stage, s.Region, s.Source, glm::dvec3(0.0) };
      if (!(shader == cpu))
      {
        if (differ++ < 5)
        {
          std::cerr << what << ": at texture point (" << s.Point.x << ", " << s.Point.y << ", "
                    << s.Point.z << ") the shader has stage " << s.Stage << ", region " << s.Region
                    << ", source " << s.Source << "; the CPU " << cpu.Stage << ", " << cpu.Region
                    << ", " << cpu.Source << "\n";
        }
        continue;
      }
      ++coverage.Regions[s.Region];
      ++coverage.Stages[s.Stage];
      ++coverage.Kinds[10 * s.Region + s.Source];
      const int unaligned = rules.Aligned ? rules.Evaluate(p, false).Region : cpu.Region;
      if (unaligned != cpu.Region)
      {
        ++coverage
            .FeatureDecided[(rules.Feature(p) < 0.0 ? 100 : 200) + 10 * unaligned + cpu.Region];
      }
      ++seen[100 * s.Stage + 10 * s.Region + s.Source];
      // The end point, in voxels (texture coordinates times the size).
      const glm::dvec3 end =
        (cpu.End - rules.Volume.Origin) / rules.Volume.Spacing + 0.5; // voxels, as ToVoxels
      const double error = glm::length(rules.ToVoxels(s.End) - end);
      worst = std::max(worst, error);
      positions += error <= PositionTolerance;
    }
    std::cout << what << ": " << compared << " samples compared, " << nearBoundary << " within "
              << Epsilon << " voxels of a decision boundary, " << differ
              << " decided differently; end points within " << worst
              << " voxels; by stage, region and source:";
    for (const auto& kv : seen)
    {
      std::cout << " " << kv.first / 100 << kv.first / 10 % 10 << kv.first % 10 << ": "
                << kv.second;
    }
    std::cout << "\n";
    Check(compared >= 100, what + ": at least 100 samples compared");
    Check(nearBoundary * 10 <= compared, what + ": at most 10% near a decision boundary");
    Check(differ == 0, what + ": the shader and the CPU decide every sample alike");
    Check(positions == compared - differ,
      what + ": every end point within " + std::to_string(PositionTolerance) + " voxels");
  }
  return coverage;
}

/// Installs the test-only debug output on a scene (a user replacement and
/// the custom uniforms that select what it writes).
void EnableDebugOutput(peeltest::Scene& scene)
{
  vtkShaderProperty* shader = scene.Volume->GetShaderProperty();
  shader->AddFragmentShaderReplacement(
    "//VTK::System::Dec", true, "//VTK::System::Dec\n#define PEEL_DEBUG_SAMPLES\n", false);
  shader->GetFragmentCustomUniforms()->SetUniformi("in_debugSampleIndex", 0);
  shader->GetFragmentCustomUniforms()->SetUniformi("in_debugSampleQuantity", 0);
  // Exact bytes: alpha 1 over black, one sample per pixel.
  scene.Renderer->SetBackground(0.0, 0.0, 0.0);
  scene.Window->SetMultiSamples(0);
}

}

int TestPeelVolumeMapperSamples(int, char*[])
{
  const int size = 48, pixels = 96;
  const double direction[3] = { 0.2, -0.6, 1.0 };
  // The debug output is the test's alone.
  {
    peeltest::Scene scene(peeltest::MakePhantom(size), pixels, pixels);
    peeltest::ShaderRecorder recorder;
    scene.Mapper->AddObserver(vtkCommand::UpdateShaderEvent, recorder.Command);
    peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
    peeltest::LookAt(scene.Renderer, scene.Phantom, 15.0, 30.0);
    scene.Window->Render();
    scene.Window->Render();
    const std::string text = peeltest::ActiveText(recorder.Source);
    Check(text.find("peelSampleVolume(") != std::string::npos &&
        text.find("peelDebug") == std::string::npos,
      "without PEEL_DEBUG_SAMPLES: the peel's shader, no debug code");
  }

  // Whether the samples compared hold each of these regions.
  auto holds = [](const Coverage& c, std::initializer_list<int> regions)
  {
    bool all = true;
    for (int region : regions)
    {
      all = all && c.Regions.count(region) > 0;
    }
    return all;
  };

  // One peel: smooth regions (the default), then the thesis's binary mask.
  {
    peeltest::Scene scene(peeltest::MakePhantom(size), pixels, pixels);
    EnableDebugOutput(scene);
    peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
    scene.Peel->SetAngle(110.0);
    peeltest::LookAt(scene.Renderer, scene.Phantom, 15.0, 30.0);
    const Coverage c = CompareScene(scene, "one peel");
    // Region 3 both ways: the flap shows, or (invisible) what lies below.
    Check(holds(c, { 0, 2, 3 }) && c.Kinds.count(30) && c.Kinds.count(31),
      "one peel: regions 0, 2, 3, region 3 direct and displaced");
    scene.Mapper->SmoothRegionsOff();
    Check(holds(CompareScene(scene, "one peel, binary regions"), { 0, 2, 3 }),
      "one peel, binary regions: regions 0, 2, 3");
  }

  // Two peels, the second on the floor of the first's opening.
  {
    peeltest::Scene scene(peeltest::MakePhantom(size), pixels, pixels);
    EnableDebugOutput(scene);
    peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
    scene.Peel->SetAngle(110.0);
    peeltest::LookAt(scene.Renderer, scene.Phantom, 15.0, 30.0);
    scene.Window->Render(); // orients the first for this view
    vtkNew<vtkPeel> second;
    PlaceOnFloor(second, scene.Peel);
    second->SetAngle(120.0);
    Check(scene.Mapper->AddPeel(second), "two peels: a second peel");
    const Coverage c = CompareScene(scene, "two peels");
    Check(c.Stages.count(0) && c.Stages.count(1) && holds(c, { 0, 2, 3 }),
      "two peels: samples of both stages, regions 0, 2, 3");
  }

  // A feature-aligned peel over the phantom's feature, at angles and from
  // views where the feature decides samples in each of its ways: the point
  // in the feature (vacated or flap-over material there is untouched) and
  // the source in it (flap material from the feature is empty, and flap
  // material over untouched material shows what lies below).
  {
    peeltest::Scene scene(peeltest::MakePhantom(size), pixels, pixels);
    EnableDebugOutput(scene);
    peeltest::PlaceOverFeature(scene.Peel, scene.Phantom);
    scene.Mapper->SetFeatureMask(scene.Phantom->GetLabelOutput());
    scene.Mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    scene.Mapper->SetAlignmentToFeature();
    const std::array<std::array<double, 3>, 3> views = { { { 60.0, 100.0, 20.0 },
      { 110.0, 100.0, 20.0 }, { 80.0, -80.0, 60.0 } } }; // angle, azimuth, elevation
    std::map<int, int> decided;
    for (const auto& view : views)
    {
      scene.Peel->SetAngle(view[0]);
      peeltest::LookAt(scene.Renderer, scene.Phantom, view[1], view[2]);
      const std::string name = "feature-aligned, angle " + std::to_string(int(view[0])) +
        ", view " + std::to_string(int(view[1])) + " " + std::to_string(int(view[2]));
      const Coverage c = CompareScene(scene, name, { 0, 16, 32, 48 });
      for (const auto& kv : c.FeatureDecided)
      {
        decided[kv.first] += kv.second;
      }
    }
    std::cout << "feature-aligned: samples the feature decided (100: the point in it, 200: its "
                 "source; + 10 * region without, + region with it):";
    for (const auto& kv : decided)
    {
      std::cout << " " << kv.first << ": " << kv.second;
    }
    std::cout << "\n";
    Check(decided[120] >= 5 && decided[130] >= 5 && decided[212] >= 5 && decided[230] >= 5,
      "feature-aligned: at least 5 samples of each way the feature decides (2 -> 0 and 3 -> 0 "
      "at the point, 1 -> 2 and 3 -> 0 at the source)");
  }

  // A curling peel.
  {
    peeltest::Scene scene(peeltest::MakePhantom(size), pixels, pixels);
    EnableDebugOutput(scene);
    peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
    scene.Peel->SetAngle(120.0);
    scene.Peel->SetTemplateTypeToCurl();
    peeltest::LookAt(scene.Renderer, scene.Phantom, 15.0, 30.0);
    Check(holds(CompareScene(scene, "curl"), { 0, 1, 2, 3 }), "curl: regions 0 to 3");
  }
  return peeltest::Result();
}
