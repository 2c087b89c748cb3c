// The peel under the volume settings a user already has: for each feature
// of the stock ray caster that the peel supports (a row of Features,
// PeelParityFeatures.h),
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
#include "PeelParityFeatures.h"
#include "PeelTestCheck.h"
#include "PeelTestExtreme.h"
#include "PeelTestScene.h"

#include "vtkExtractVOI.h"
#include "vtkImageShiftScale.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
using namespace peelparity;
using peeltest::Check;

const char* const SetupNames[NumberOfSetups] = { "one peel", "two peels", "feature-aligned" };
const char* const ModeNames[2] = { "template", "analytic" };

// A rig for one cell: the feature applied, the peels of the setup placed,
// the view set; the peels open.
std::unique_ptr<peeltest::Rig> MakeRig(vtkPeelPhantomSource* phantom, vtkAlgorithm* source,
  vtkImageData* labels, const Feature& feature, int mode, Setup setup, vtkPeel* second)
{
  auto rig = std::unique_ptr<peeltest::Rig>(new peeltest::Rig(source, 256));
  const double above = feature.Upper() ? 30.0 : 0.0;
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
  vtkSmartPointer<vtkAlgorithm> components[5];
  for (int scene = 0; scene < 3; ++scene)
  {
    components[scene] =
      peeltest::MakeComponents(phantom, static_cast<peeltest::ComponentScene>(scene));
  }
  components[3] = peeltest::MakeComponents(
    upper->GetOutputPort(), upperLabels->GetOutputPort(), peeltest::LabelOverlay);
  components[4] =
    peeltest::MakeComponents(upper->GetOutputPort(), upperLabels->GetOutputPort(), peeltest::RGBA);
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
        vtkAlgorithm* sources[8] = { phantom, upper, inverted, components[0], components[1],
          components[2], components[3], components[4] };
        vtkImageData* labels =
          feature.Upper() ? upperLabels->GetOutput() : phantom->GetLabelOutput();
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
