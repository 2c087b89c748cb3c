// Feature-aligned peels (thesis Eq. 3.5 and Fig. 5.4): the same peel
// over the phantom's inner feature, axis-aligned (left: the cut plane runs
// through the feature, whose upper half goes with the flap) and aligned with
// the feature (right: the feature stays whole in the opening, and the flap
// has a feature-shaped hole). Checked by:
//  - the baseline image of both (PeelRegressionTest.h's bounds);
//  - the GPU feature-aligned peel against vtkPeelDeformFilter's
//    feature-aligned output rendered by the stock ray caster, with the
//    bounds of TestPeelVolumeMapperDeformReference's comparison; a negative
//    control (the CPU peel axis-aligned) must exceed them;
//  - the feature's texture coordinates: on a phantom with anisotropic
//    spacing and a shifted origin, a peel aligned with the bone shell
//    agrees with the CPU as well;
//  - vtkPeelPicker picks the feature-aligned peel as it is drawn;
//  - a cropped volume and mask (extents not starting at 0) draw as the same
//    images with extents from 0;
//  - the density and the mask are not modified.
#include "PeelRegressionTest.h"
#include "PeelTestExtreme.h"

#include "vtkCamera.h"
#include "vtkExtractVOI.h"
#include "vtkPeelPicker.h"

namespace
{
/// Pixel box (x0, x1, y0, y1) of the phantom's inner feature's bounds.
void FeatureScreenBox(vtkRenderer* renderer, vtkPeelPhantomSource* phantom, int box[4])
{
  double c[3], a[3], f[3], radius;
  phantom->GetOuterEllipsoid(c, a);
  vtkPeelPhantomSource::GetFeatureSphere(f, &radius);
  const int* size = renderer->GetRenderWindow()->GetSize();
  box[0] = size[0] - 1;
  box[1] = 0;
  box[2] = size[1] - 1;
  box[3] = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double p[3];
    for (int i = 0; i < 3; ++i)
    {
      p[i] = c[i] + a[i] * (f[i] + (((corner >> i) & 1) ? radius : -radius));
    }
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    box[0] = std::max(0, std::min(box[0], static_cast<int>(d[0]) - 2));
    box[1] = std::min(size[0] - 1, std::max(box[1], static_cast<int>(d[0]) + 2));
    box[2] = std::max(0, std::min(box[2], static_cast<int>(d[1]) - 2));
    box[3] = std::min(size[1] - 1, std::max(box[3], static_cast<int>(d[1]) + 2));
  }
}

vtkSmartPointer<vtkImageData> Crop(vtkImageData* image, const int box[4])
{
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(box[0], box[1], box[2], box[3], 0, 0);
  voi->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(voi->GetOutput());
  return out;
}
}

int TestPeelVolumeMapperFeature(int argc, char* argv[])
{
  using peeltest::Check;

  // The baseline: axis-aligned left, feature-aligned right, one camera.
  auto phantom = peeltest::MakePhantom(96);
  const uint64_t densityHash = peeltest::HashScalars(phantom->GetDensityOutput());
  const uint64_t labelHash = peeltest::HashScalars(phantom->GetLabelOutput());
  vtkNew<vtkPeel> peel;
  peeltest::PlaceOverFeature(peel, phantom);
  peel->SetAngle(110.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 200);
  vtkNew<vtkPeelVolumeMapper> mappers[2];
  vtkNew<vtkRenderer> renderers[2];
  vtkSmartPointer<vtkVolume> volumes[2];
  for (int i = 0; i < 2; ++i)
  {
    peeltest::ConfigureMapper(mappers[i], phantom);
    mappers[i]->SetPeel(peel);
    mappers[i]->SetFeatureMask(phantom->GetLabelOutput());
    mappers[i]->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    volumes[i] = peeltest::MakeVolume(mappers[i]);
    renderers[i]->AddVolume(volumes[i]);
    renderers[i]->SetBackground(0.1, 0.1, 0.15);
    renderers[i]->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    window->AddRenderer(renderers[i]);
  }
  mappers[1]->SetAlignmentToFeature();
  renderers[1]->SetActiveCamera(renderers[0]->GetActiveCamera());
  peeltest::LookAt(renderers[0], phantom, 20.0, 50.0);
  renderers[0]->GetActiveCamera()->Zoom(1.2);
  renderers[1]->ResetCameraClippingRange();
  window->Render();
  const bool baseline = peeltest::RegressionTest(window, argc, argv);
  Check(baseline, "axis- and feature-aligned peels match the baseline");

  // GPU against CPU, feature-aligned, on a 256^2 view of an 80^3 phantom;
  // then with anisotropic spacing and a shifted origin.
  for (int grid = 0; grid < 2; ++grid)
  {
    auto source = peeltest::MakePhantom(80);
    if (grid == 1)
    {
      source->SetSpacing(0.8, 1.0, 1.3);
      source->SetOrigin(-20.0, 5.0, 3.0);
      source->Update();
    }
    peeltest::Rig rig(source, 256);
    peeltest::PlaceOverFeature(rig.Peel, source);
    rig.Peel->SetAngle(120.0);
    // On the second grid the feature is the bone shell, which the peel's
    // opening cuts across: the alignment then changes much of the image.
    const int label = grid == 0 ? vtkPeelPhantomSource::Feature : vtkPeelPhantomSource::Bone;
    rig.Mapper->SetFeatureMask(source->GetLabelOutput());
    rig.Mapper->SetFeatureLabel(label);
    rig.Mapper->SetAlignmentToFeature();
    rig.Deform->SetFeatureMask(source->GetLabelOutput());
    rig.Deform->SetFeatureLabel(label);
    rig.Deform->SetAlignmentToFeature();
    peeltest::LookAt(rig.Renderer, source, 20.0, 50.0);
    auto gpu = rig.Render(0); // also sets the peel's matrix for this view
    auto cpu = rig.Render(2);
    const auto d = peeltest::Compare(gpu, cpu);
    rig.Deform->SetAlignmentToAxis();
    auto axis = rig.Render(2);
    // The alignment with the inner feature changes the image only around
    // it: there the control compares the feature's screen box.
    int box[4] = { 0, 255, 0, 255 };
    if (grid == 0)
    {
      FeatureScreenBox(rig.Renderer, source, box);
    }
    const auto control = peeltest::Compare(Crop(gpu, box), Crop(axis, box));
    const auto local = peeltest::Compare(Crop(gpu, box), Crop(cpu, box));
    std::cout << (grid ? "anisotropic grid, bone" : "isotropic grid, inner feature")
              << ": GPU vs CPU feature-aligned RMSE " << d.RMSE << ", max " << d.Max
              << ", block RMSE " << d.BlockRMSE << "; in the compared box: RMSE " << local.RMSE
              << ", block RMSE " << local.BlockRMSE << ", control (CPU axis-aligned) RMSE "
              << control.RMSE << ", block RMSE " << control.BlockRMSE << "\n";
    // TestPeelVolumeMapperDeformReference's bounds for the same comparison.
    Check(d.Valid && d.RMSE <= 10.7 && d.BlockRMSE <= 5.4,
      "the GPU feature-aligned peel matches the CPU reference");
    Check(control.BlockRMSE > 5.4 && control.BlockRMSE > 2.0 * local.BlockRMSE,
      "the comparison tells the feature-aligned peel from the axis-aligned one");
    if (grid == 0)
    {
      // vtkPeelPicker picks with the mapper's rules: through the opening,
      // at the feature's top, it hits the feature's dome when aligned, and
      // the cut through it (deeper) when not.
      double c[3], a[3], f[3], radius;
      source->GetOuterEllipsoid(c, a);
      vtkPeelPhantomSource::GetFeatureSphere(f, &radius);
      // A point of the feature's dome inside the opening (half a radius
      // along the peel's x axis from the hinge, which runs over the
      // feature's centre).
      rig.Render(0);
      vtkMatrix4x4* m = rig.Peel->GetTemplateMatrix();
      double x[3] = { m->GetElement(0, 0), m->GetElement(1, 0), m->GetElement(2, 0) };
      const double xl = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      double top[3];
      for (int i = 0; i < 3; ++i)
      {
        top[i] = c[i] + a[i] * f[i] + 0.5 * radius * a[i] * x[i] / xl;
      }
      top[2] += 0.8 * radius * a[2];
      rig.Render(0);
      rig.Renderer->SetWorldPoint(top[0], top[1], top[2], 1.0);
      rig.Renderer->WorldToDisplay();
      double pixel[3];
      rig.Renderer->GetDisplayPoint(pixel); // a copy: Pick moves the renderer's
      vtkNew<vtkPeelPicker> picker;
      double z[2];
      for (int alignment : { vtkPeelFeatureField::Feature, vtkPeelFeatureField::Axis })
      {
        rig.Mapper->SetAlignment(alignment);
        rig.Render(0);
        picker->Pick(pixel[0], pixel[1], 0.0, rig.Renderer);
        // The hit's normalised radius in the feature's ellipsoid (1 on its
        // surface).
        const double* q = picker->GetPickPosition();
        double r2 = 0.0;
        for (int i = 0; i < 3; ++i)
        {
          const double d = (q[i] - c[i] - a[i] * f[i]) / (radius * a[i]);
          r2 += d * d;
        }
        z[alignment == vtkPeelFeatureField::Feature ? 0 : 1] = std::sqrt(r2);
        Check(picker->GetPeelPicked(), "the pick goes through the peel");
      }
      std::cout << "pick toward the feature's dome: normalised radius " << z[0] << " aligned, "
                << z[1] << " axis-aligned\n";
      Check(std::abs(z[0] - 1.0) < 0.15 && z[1] < 0.8,
        "the picker sees the feature-aligned peel: the dome when aligned, the cut inside the "
        "feature when not");
      rig.Mapper->SetAlignmentToFeature();
    }
    Check(rig.Errors->GetErrorMessage().empty(), "no errors");
  }

  // A cropped volume and mask (extents that do not start at 0, as
  // vtkExtractVOI leaves them): the feature is found where it is, exactly as
  // in the same images with their extents moved to start at 0.
  {
    auto source = peeltest::MakePhantom(80);
    vtkNew<vtkExtractVOI> density;
    vtkNew<vtkExtractVOI> labels;
    density->SetInputConnection(source->GetOutputPort(0));
    labels->SetInputConnection(source->GetOutputPort(1));
    for (vtkExtractVOI* voi : { density.Get(), labels.Get() })
    {
      voi->SetVOI(6, 79, 4, 75, 10, 79);
      voi->Update();
    }
    peeltest::Rig rig(density, 256);
    peeltest::PlaceOverFeature(rig.Peel, source);
    rig.Peel->SetAngle(120.0);
    rig.Mapper->SetFeatureMask(labels->GetOutput());
    rig.Mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    rig.Mapper->SetAlignmentToFeature();
    peeltest::LookAt(rig.Renderer, source, 20.0, 50.0);
    auto cropped = rig.Render(0);
    vtkNew<vtkImageData> movedDensity;
    vtkNew<vtkImageData> movedLabels;
    movedDensity->DeepCopy(density->GetOutput());
    movedLabels->DeepCopy(labels->GetOutput());
    peeltest::StartExtentAtZero(movedDensity);
    peeltest::StartExtentAtZero(movedLabels);
    rig.Mapper->SetInputData(movedDensity);
    rig.Mapper->SetFeatureMask(movedLabels);
    auto moved = rig.Render(0);
    rig.Mapper->SetAlignmentToAxis();
    auto axis = rig.Render(0);
    const auto d = peeltest::Compare(cropped, moved);
    const auto control = peeltest::Compare(cropped, axis);
    std::cout << "cropped extents: against extents from 0 RMSE " << d.RMSE << ", max " << d.Max
              << "; control (axis-aligned) RMSE " << control.RMSE << "\n";
    Check(d.Valid && d.RMSE < 0.1 && control.RMSE > 2.0,
      "a cropped volume and mask align the peel with the feature where it is");
    Check(rig.Errors->GetErrorMessage().empty(), "cropped extents: no errors");
  }

  Check(peeltest::HashScalars(phantom->GetDensityOutput()) == densityHash &&
      peeltest::HashScalars(phantom->GetLabelOutput()) == labelHash,
    "the density and the mask are not modified");
  return peeltest::Result();
}
