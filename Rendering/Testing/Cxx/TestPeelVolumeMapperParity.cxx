// The peel under the volume settings a user already has: for each feature
// of the stock ray caster that the peel supports (a row of Features below),
// in both sampling modes (template, analytic) and with one peel, two peels
// and a feature-aligned peel:
//  - no "without the peel" warning, no error;
//  - at angle 0, the stock mapper's image with the same feature, up to
//    rounding (one peel);
//  - open, vtkPeelDeformFilter's output drawn by the stock mapper with the
//    same feature, within the cell's bounds: the largest RMSE and block RMSE
//    measured on llvmpipe plus 20% (docs/ACCURACY.md, "Image-test bounds");
//  - the feature changes about as many pixels of the GPU image as of the
//    CPU reference (against composite blending: jittering acts inside the
//    peel's stretches as outside them);
//  - a negative control per feature (the CPU peel 30 degrees off) that
//    exceeds the one-peel template bound.
// The minimum, average and additive rows' CPU reference leaves empty space
// out as the shader does: the stock mapper reads the deform filter's
// material mask as its binary mask input (Rig::UseMaterialMask).
// With PEEL_EXTREME_DUMP set to a folder, each cell's two images are
// written there (feature-mode-setup-gpu.png, -cpu.png); PEEL_PARITY_FEATURE
// (the start of a row's name) runs only the rows it names.
// Composite blending with the phantom preset is the first row: the others
// are compared with the same rules.
#include "PeelTestCheck.h"
#include "PeelTestComponents.h"
#include "PeelTestExtreme.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkExtractVOI.h"
#include "vtkImageShiftScale.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
using peeltest::Check;

enum Setup
{
  OnePeel,
  TwoPeels,
  FeatureAligned,
  NumberOfSetups
};
const char* const SetupNames[NumberOfSetups] = { "one peel", "two peels", "feature-aligned" };
const char* const ModeNames[2] = { "template", "analytic" };

struct Bound
{
  double RMSE;
  double BlockRMSE;
};

struct Feature
{
  std::string Name;
  // Configures the property all three mappers share, and the mappers.
  std::function<void(peeltest::Rig&)> Apply;
  // Per sampling mode and setup.
  Bound Bounds[2][NumberOfSetups];
  int AngleZeroMax;
  // The scene: the whole phantom, or its upper half seen from above (a
  // projection of the whole phantom shows its bone shell behind any
  // opening: only with the lower half gone does the peel show), or that
  // half inverted (255 - density: a minimum intensity projection of the
  // phantom shows its air, 0, wherever a ray meets it; inverted, the bone
  // shell is the minimum and air the maximum).
  // Or the whole phantom's scalars of several components
  // (PeelTestComponents.h).
  enum Scenes
  {
    Whole,
    UpperHalf,
    InvertedUpperHalf,
    LabelOverlay,
    LuminanceAlpha,
    RGBA
  };
  Scenes Scene = Whole;
};

// The three mappers of a rig: the peel's, the stock one and the CPU
// reference's.
std::vector<vtkGPUVolumeRayCastMapper*> AllMappers(peeltest::Rig& rig)
{
  return { rig.Mapper.Get(), rig.StockMapper.Get(), rig.ReferenceMapper.Get() };
}

// The blend mode of all three mappers.
std::function<void(peeltest::Rig&)> Blend(int mode)
{
  return [mode](peeltest::Rig& rig)
  {
    for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
    {
      m->SetBlendMode(mode);
    }
  };
}

// A reduction that must leave empty space out rather than read the empty
// value there (minimum, average, additive): the blend mode of all three
// mappers, and the CPU reference reads the deform filter's material mask
// as the stock mapper's mask input.
std::function<void(peeltest::Rig&)> Reduce(int mode)
{
  return [mode](peeltest::Rig& rig)
  {
    Blend(mode)(rig);
    rig.UseMaterialMask();
  };
}

// A binary mask (the mapper's SetMaskInput) that masks out the half of the
// volume beyond a plane through the peel's opening (x above the phantom's
// centre plus a tenth of its x semi-axis), on the peel mapper and the
// stock mapper; the CPU reference deforms with the same mask, read where
// each value comes from, and draws its material mask as the stock mapper's
// binary mask.
void MaskHalf(peeltest::Rig& rig)
{
  vtkImageData* image = vtkImageData::SafeDownCast(rig.StockMapper->GetInput());
  double bounds[6];
  image->GetBounds(bounds);
  const double cut = 0.5 * (bounds[0] + bounds[1]) + 0.1 * 0.5 * (bounds[1] - bounds[0]);
  auto mask = peeltest::MaskBeyondX(image, cut);
  for (vtkGPUVolumeRayCastMapper* m : { static_cast<vtkGPUVolumeRayCastMapper*>(rig.Mapper.Get()),
         static_cast<vtkGPUVolumeRayCastMapper*>(rig.StockMapper.Get()) })
  {
    m->SetMaskInput(mask);
    m->SetMaskTypeToBinary();
  }
  rig.Deform->SetBinaryMaskData(mask);
  rig.UseMaterialMask();
}

// Cropping on all three mappers: the sub-volume left of a plane through
// the peel's opening (x below the phantom's centre plus a fifth of its x
// semi-axis), in the displayed space as the ray caster crops.
void Crop(peeltest::Rig& rig)
{
  double bounds[6];
  vtkImageData::SafeDownCast(rig.StockMapper->GetInputDataObject(0, 0))->GetBounds(bounds);
  const double cut = 0.5 * (bounds[0] + bounds[1]) + 0.2 * 0.5 * (bounds[1] - bounds[0]);
  for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
  {
    m->CroppingOn();
    m->SetCroppingRegionPlanes(
      bounds[0] - 1.0, cut, bounds[2] - 1.0, bounds[3] + 1.0, bounds[4] - 1.0, bounds[5] + 1.0);
    m->SetCroppingRegionFlagsToSubVolume();
  }
}

// A gradient-opacity function over the phantom's scalar range, as 3D
// Slicer's presets carry one: homogeneous tissue fades, boundaries stay.
void AddGradientOpacity(vtkVolumeProperty* property)
{
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(0.0, 0.0);
  gradient->AddPoint(5.0, 0.05);
  gradient->AddPoint(25.0, 1.0);
  gradient->AddPoint(255.0, 1.0);
  property->SetGradientOpacity(gradient);
}

// The phantom preset as a 2D transfer function over the input's scalar
// range (vtkPeelTransferFunctionPresets::ApplyPhantom2D); the CPU reference
// decides region 3 by the table's visibility rule. Its gradient magnitudes
// are central differences per voxel of its twice finer grid, half the
// input's on a smooth field; the table's boundary ramp ends at a fraction
// of the phantom's boundary gradients, and on this scene the finer grid's
// cut faces matter more (one peel, shaded: RMSE 9.6 on the finer grid, 10.0
// on the input's).
void Table2D(peeltest::Rig& rig)
{
  double range[2];
  vtkImageData::SafeDownCast(rig.StockMapper->GetInput())->GetScalarRange(range);
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(rig.Property, range);
  vtkNew<vtkPiecewiseFunction> visible;
  vtkPeelTransferFunction2D::ComputeVisibility(
    rig.Property->GetTransferFunction2D(), range, visible);
  rig.Deform->SetScalarOpacity(visible);
}

// Several components, drawn with the scene's settings; the CPU reference
// reads them the same way.
std::function<void(peeltest::Rig&)> Components(peeltest::ComponentScene scene)
{
  return [scene](peeltest::Rig& rig)
  {
    peeltest::ApplyComponents(rig.Property, scene);
    peeltest::MatchComponents(rig.Deform, rig.Property, scene);
  };
}

// Bounds: the largest values measured in either sampling mode, plus 20%.
// AngleZeroMax: the largest channel difference at angle 0 (jittering: one
// pixel in 65536 differs by 2, where the lattice arithmetic rounds
// differently from the stock ray's).
std::vector<Feature> Features()
{
  return {
    { "composite", [](peeltest::Rig&) {},
      { { { 10.6, 5.3 }, { 10.5, 5.2 }, { 9.0, 3.0 } },
        { { 10.6, 5.3 }, { 10.5, 5.2 }, { 9.0, 3.0 } } },
      1 },
    { "gradient opacity, shaded", [](peeltest::Rig& rig) { AddGradientOpacity(rig.Property); },
      { { { 10.5, 5.9 }, { 10.6, 5.8 }, { 9.4, 3.4 } },
        { { 10.5, 5.9 }, { 10.6, 5.8 }, { 9.4, 3.4 } } },
      1 },
    { "gradient opacity, unshaded",
      [](peeltest::Rig& rig)
      {
        AddGradientOpacity(rig.Property);
        rig.Property->ShadeOff();
      },
      { { { 10.0, 6.1 }, { 9.9, 5.8 }, { 9.1, 4.0 } },
        { { 10.0, 6.1 }, { 9.9, 5.8 }, { 9.1, 4.0 } } },
      1 },
    { "jittering",
      [](peeltest::Rig& rig)
      {
        for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
        {
          m->UseJitteringOn();
        }
      },
      { { { 10.6, 5.2 }, { 10.5, 5.1 }, { 8.9, 2.9 } },
        { { 10.6, 5.2 }, { 10.5, 5.1 }, { 8.9, 2.9 } } },
      2 },
    { "cropping", Crop,
      { { { 8.6, 3.9 }, { 8.6, 4.0 }, { 7.5, 1.9 } },
        { { 8.6, 3.9 }, { 8.6, 4.0 }, { 7.5, 1.9 } } },
      1 },
    { "binary mask", MaskHalf,
      { { { 9.9, 3.92 }, { 9.9, 4.0 }, { 8.4, 2.13 } },
        { { 9.9, 3.92 }, { 9.9, 4.0 }, { 8.4, 2.13 } } },
      1 },
    { "maximum intensity", Blend(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND),
      { { { 8.4, 3.6 }, { 8.9, 3.7 }, { 6.8, 3.1 } },
        { { 8.4, 3.6 }, { 8.9, 3.7 }, { 6.8, 3.1 } } },
      0, Feature::UpperHalf },
    { "minimum intensity",
      [](peeltest::Rig& rig)
      {
        Reduce(vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)(rig);
        peeltest::InvertedPhantomColors(rig.Property);
        // The CPU reference's empty value is air's, which a minimum never
        // picks: where the stock mapper interpolates between material and
        // empty points beside the mask's boundary, the empty value does not
        // win the minimum.
        rig.Deform->SetEmptyValue(255.0);
      },
      { { { 8.1, 3.2 }, { 8.5, 3.3 }, { 6.4, 2.63 } },
        { { 8.1, 3.2 }, { 8.5, 3.3 }, { 6.4, 2.63 } } },
      0, Feature::InvertedUpperHalf },
    { "average intensity",
      [](peeltest::Rig& rig)
      {
        Reduce(vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)(rig);
        // Air left out of the average, as a user of a CT or MRI would.
        for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
        {
          m->SetAverageIPScalarRange(20.0, 255.0);
        }
      },
      { { { 1.8, 1.07 }, { 2.0, 1.16 }, { 3.5, 2.4 } },
        { { 1.8, 1.07 }, { 2.0, 1.16 }, { 3.5, 2.4 } } },
      1, Feature::UpperHalf },
    { "additive",
      [](peeltest::Rig& rig)
      {
        Reduce(vtkVolumeMapper::ADDITIVE_BLEND)(rig);
        // Additive blending draws every fragment of the ray caster's box
        // opaque (black where nothing adds up), and with the window's
        // multisampling the stock box's silhouette pixels are partly
        // covered; the peel's proxy box is larger and decides by the ray
        // through the pixel's centre, so there the two differ (measured with
        // 4 samples: up to 38 levels in 0.9% of the pixels, all on the
        // silhouette). Without multisampling both draw the same pixels.
        rig.Window->SetMultiSamples(0);
        // The CPU reference's box is the deform filter's output, grown to
        // hold the flap, and the stock mapper paints all of it (black where
        // nothing adds up), where the peel draws nothing beside the volume
        // and the flap. On a black background, as additive renderings are
        // usually shown, the two agree there and the comparison sees the
        // peel.
        rig.Renderer->SetBackground(0.0, 0.0, 0.0);
      },
      { { { 4.6, 1.79 }, { 5.2, 1.69 }, { 6.2, 2.2 } },
        { { 4.6, 1.79 }, { 5.2, 1.69 }, { 6.2, 2.2 } } },
      0, Feature::UpperHalf },
    { "slice",
      [](peeltest::Rig& rig)
      {
        Blend(vtkVolumeMapper::SLICE_BLEND)(rig);
        // A plane across the peels' openings, face on to the view.
        peeltest::PhantomSlice(
          rig.Property, vtkImageData::SafeDownCast(rig.StockMapper->GetInput()));
      },
      { { { 11.2, 3.45 }, { 11.2, 3.45 }, { 7.8, 1.52 } },
        { { 11.2, 3.45 }, { 11.2, 3.45 }, { 7.8, 1.52 } } },
      0 },
    { "2D transfer function, shaded", Table2D,
      { { { 11.5, 6.5 }, { 11.6, 6.4 }, { 10.2, 4.2 } },
        { { 11.5, 6.5 }, { 11.6, 6.4 }, { 10.2, 4.2 } } },
      1 },
    { "2D transfer function, unshaded",
      [](peeltest::Rig& rig)
      {
        Table2D(rig);
        rig.Property->ShadeOff();
      },
      { { { 8.3, 5.4 }, { 8.2, 5.3 }, { 7.4, 3.95 } },
        { { 8.3, 5.4 }, { 8.2, 5.3 }, { 7.4, 3.95 } } },
      1 },
    { "two independent components", Components(peeltest::LabelOverlay),
      { { { 10.5, 5.2 }, { 10.5, 5.2 }, { 9.2, 3.25 } },
        { { 10.5, 5.2 }, { 10.5, 5.2 }, { 9.2, 3.25 } } },
      1, Feature::LabelOverlay },
    { "luminance and alpha", Components(peeltest::LuminanceAlpha),
      { { { 3.85, 2.5 }, { 4.05, 2.55 }, { 4.45, 2.95 } },
        { { 3.85, 2.5 }, { 4.05, 2.55 }, { 4.45, 2.95 } } },
      1, Feature::LuminanceAlpha },
    { "RGBA", Components(peeltest::RGBA),
      { { { 10.6, 5.8 }, { 10.4, 5.3 }, { 9.5, 4.4 } },
        { { 10.6, 5.8 }, { 10.4, 5.3 }, { 9.5, 4.4 } } },
      1, Feature::RGBA },
    { "isosurface, unshaded",
      [](peeltest::Rig& rig)
      {
        Blend(vtkVolumeMapper::ISOSURFACE_BLEND)(rig);
        peeltest::PhantomIsosurfaces(rig.Property);
        // Unshaded, the comparison sees where the surfaces are. Lit, an
        // opaque surface's colour is its normal's, and on the cut faces
        // both renderings' normals are step and grid noise (the CPU
        // reference's checkered grid, the shader's stripes where the cut
        // meets the samples), which hides the peel: measured on this scene,
        // block RMSE 4.0 against 4.8 for the control 30 degrees off.
        // TestPeelVolumeMapperIsosurface shows the lit surfaces.
        rig.Property->ShadeOff();
      },
      { { { 3.2, 0.82 }, { 3.35, 0.80 }, { 3.7, 0.98 } },
        { { 3.2, 0.82 }, { 3.35, 0.80 }, { 3.7, 0.98 } } },
      0 },
  };
}

// A rig for one cell: the feature applied, the peels of the setup placed,
// the view set; the peels open.
std::unique_ptr<peeltest::Rig> MakeRig(vtkPeelPhantomSource* phantom, vtkAlgorithm* source,
  vtkImageData* labels, const Feature& feature, int mode, Setup setup, vtkPeel* second)
{
  auto rig = std::unique_ptr<peeltest::Rig>(new peeltest::Rig(source, 256));
  const double above =
    feature.Scene == Feature::UpperHalf || feature.Scene == Feature::InvertedUpperHalf ? 30.0 : 0.0;
  feature.Apply(*rig);
  if (mode == 1)
  {
    rig->Mapper->SetSamplingModeToAnalytic();
  }
  if (setup == FeatureAligned)
  {
    peeltest::PlaceOverFeature(rig->Peel, phantom);
    rig->Peel->SetAngle(120.0);
    rig->Mapper->SetFeatureMask(labels);
    rig->Mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    rig->Mapper->SetAlignmentToFeature();
    rig->Deform->SetFeatureMask(labels);
    rig->Deform->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    rig->Deform->SetAlignmentToFeature();
    peeltest::LookAt(rig->Renderer, phantom, 20.0, 50.0 + above);
    return rig;
  }
  const double direction[3] = { 0.2, -0.6, 1.0 };
  peeltest::PlaceOnSurface(rig->Peel, phantom, direction, 0.5);
  rig->Peel->SetAngle(110.0);
  peeltest::LookAt(rig->Renderer, phantom, 15.0, 30.0 + above);
  if (setup == TwoPeels)
  {
    rig->RenderPeel(); // orients the first peel for this view
    peeltest::PlaceOnFloor(second, rig->Peel);
    second->SetAngle(120.0);
    rig->Mapper->AddPeel(second);
    rig->Deform->AddPeel(second);
  }
  return rig;
}

// The fraction of pixels where two images differ by more than 16 levels in
// some channel: what a change of the scene changes, not the rounding and
// resampling differences between renderings.
double Changed(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  vtkIdType changed = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    int most = 0;
    for (int c = 0; c < 3; ++c)
    {
      most = std::max(most, std::abs(int(pa->GetValue(3 * i + c)) - pb->GetValue(3 * i + c)));
    }
    changed += most > 16;
  }
  return double(changed) / std::max<vtkIdType>(pa->GetNumberOfTuples(), 1);
}

void Report(const std::string& what, const peeltest::Difference& d)
{
  std::cout << what << ": RMSE " << d.RMSE << ", max " << d.Max << ", block RMSE " << d.BlockRMSE
            << ", differing pixels " << 100.0 * d.DiffFraction << "%\n";
}
}

int TestPeelVolumeMapperParity(int, char*[])
{
  auto phantom = peeltest::MakePhantom(80);
  // The phantom's upper half (z from its centre up), density and labels.
  vtkNew<vtkExtractVOI> upper;
  vtkNew<vtkExtractVOI> upperLabels;
  upper->SetInputConnection(phantom->GetOutputPort(0));
  upperLabels->SetInputConnection(phantom->GetOutputPort(1));
  for (vtkExtractVOI* voi : { upper.Get(), upperLabels.Get() })
  {
    voi->SetVOI(0, 79, 0, 79, 40, 79);
    voi->Update();
  }
  vtkNew<vtkImageShiftScale> inverted; // 255 - density
  inverted->SetInputConnection(upper->GetOutputPort());
  inverted->SetShift(-255.0);
  inverted->SetScale(-1.0);
  inverted->Update();
  vtkSmartPointer<vtkAlgorithm> components[3];
  for (int scene = 0; scene < 3; ++scene)
  {
    components[scene] =
      peeltest::MakeComponents(phantom, static_cast<peeltest::ComponentScene>(scene));
  }
  const std::vector<Feature> features = Features();
  vtkSmartPointer<vtkImageData> composite[2][NumberOfSetups][2];
  // PEEL_PARITY_FEATURE (a name's start) runs only the rows it names.
  const char* only = std::getenv("PEEL_PARITY_FEATURE");
  for (const Feature& feature : features)
  {
    if (only && feature.Name.compare(0, std::strlen(only), only) != 0)
    {
      continue;
    }
    for (int mode = 0; mode < 2; ++mode)
    {
      for (int s = 0; s < NumberOfSetups; ++s)
      {
        const Setup setup = static_cast<Setup>(s);
        const std::string cell = feature.Name + ", " + ModeNames[mode] + ", " + SetupNames[setup];
        vtkNew<vtkPeel> second;
        vtkAlgorithm* sources[6] = { phantom, upper, inverted, components[0], components[1],
          components[2] };
        const bool half =
          feature.Scene == Feature::UpperHalf || feature.Scene == Feature::InvertedUpperHalf;
        vtkImageData* labels = half ? upperLabels->GetOutput() : phantom->GetLabelOutput();
        auto rig = MakeRig(phantom, sources[feature.Scene], labels, feature, mode, setup, second);

        auto gpu = rig->RenderPeelChecked(cell);
        auto cpu = rig->RenderReference();
        const auto d = peeltest::Compare(gpu, cpu);
        Report(cell + ": GPU vs CPU", d);
        const std::string file = std::to_string(&feature - &features[0]) + "-" +
          std::to_string(mode) + "-" + std::to_string(s);
        peeltest::Dump(gpu, file + "-gpu");
        peeltest::Dump(cpu, file + "-cpu");
        const Bound& bound = feature.Bounds[mode][setup];
        // The feature is in effect, and acts through the peel as it does
        // on the CPU-peeled volume: it changes about as many pixels of the
        // GPU image as of the CPU reference.
        // The peel changes about as many pixels of the GPU image as of the
        // CPU reference (against the unpeeled stock image; measured: 0.83
        // to 1.01 of them, fewer where the CPU's grid ramps across the cut
        // surfaces; the bounds are 20% beyond).
        auto unpeeled = rig->RenderStock();
        const double opened = Changed(gpu, unpeeled);
        const double cpuOpened = Changed(cpu, unpeeled);
        const double openedRatio = opened / std::max(cpuOpened, 1e-9);
        std::cout << cell << ": pixels the peel changes " << 100.0 * opened << "% (CPU reference "
                  << 100.0 * cpuOpened << "%, ratio " << openedRatio << ")\n";
        Check(opened > 0.02 && openedRatio > 0.66 && openedRatio < 1.21,
          cell + ": the peel changes the GPU image as it changes the CPU reference");
        if (feature.Scene != Feature::Whole ||
          (&feature != &features[0] && !composite[mode][setup][0]))
        {
          // Another scene than composite's, or composite's row not run:
          // nothing to compare with.
        }
        else if (&feature == &features[0])
        {
          composite[mode][setup][0] = gpu;
          composite[mode][setup][1] = cpu;
        }
        else
        {
          const auto change = peeltest::Compare(gpu, composite[mode][setup][0]);
          const auto cpuChange = peeltest::Compare(cpu, composite[mode][setup][1]);
          const double ratio = change.DiffFraction / std::max(cpuChange.DiffFraction, 1e-9);
          std::cout << cell << ": pixels changed against composite " << 100.0 * change.DiffFraction
                    << "% (CPU reference " << 100.0 * cpuChange.DiffFraction << "%, ratio " << ratio
                    << ")\n";
          Check(
            change.Valid && change.DiffFraction > 0.05, cell + ": the feature changes the image");
          Check(ratio > 0.8 && ratio < 1.25,
            cell + ": the feature changes the GPU image as it changes the CPU reference");
        }
        Check(d.Valid && d.RMSE <= bound.RMSE && d.BlockRMSE <= bound.BlockRMSE,
          cell + ": the GPU peel matches the CPU reference");

        if (setup == OnePeel)
        {
          // Angle 0 displaces nothing: the stock image with the feature.
          rig->Peel->SetAngle(0.0);
          auto closed = rig->RenderPeelChecked(cell);
          auto stock = rig->RenderStock();
          peeltest::Dump(closed, file + "-angle0");
          peeltest::Dump(stock, file + "-stock");
          const auto zero = peeltest::Compare(closed, stock);
          Report(cell + ": angle 0 vs stock", zero);
          Check(zero.Valid && zero.Max <= feature.AngleZeroMax && zero.DiffFraction < 0.001,
            cell + ": at angle 0, the stock image up to rounding");
          rig->Peel->SetAngle(110.0);
        }
        if (setup == OnePeel && mode == 0)
        {
          // Negative control: the GPU at 110 degrees against the CPU at 80.
          auto open = rig->RenderPeel();
          rig->Peel->SetAngle(80.0);
          const auto control = peeltest::Compare(open, rig->RenderReference());
          rig->Peel->SetAngle(110.0);
          Report(cell + ": control, CPU 30 degrees off", control);
          Check(control.BlockRMSE > bound.BlockRMSE,
            cell + ": the comparison tells a wrong peel from a right one");
        }
        rig->CheckNoMessages(cell);
      }
    }
  }
  return peeltest::Result();
}
