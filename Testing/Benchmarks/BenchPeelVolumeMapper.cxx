// Frame time of vtkPeelVolumeMapper against the stock
// vtkOpenGLGPUVolumeRayCastMapper, in the same process and window.
//
// Usage: BenchPeelVolumeMapper [voxels=256] [pixels=512] [frames=21] [configurations]
//
// configurations: a list of the indices below, such as 0,2,9,10 (default: all).
// The stock mapper (0) is always measured: it is the unit.
//
// The thesis's configuration: a 256^3 phantom at 512x512, shading on, a
// peel with half extents 0.6/0.5/0.6 of the volume's half size, sample
// distance 0.5 voxel. Both mappers render the same camera path (a slow orbit)
// and the median frame time of each is reported with their ratio. Frames
// alternate between the two mappers (both volumes stay in the renderer; one
// is visible at a time) so that drifts in machine load hit both.
// Needs an X display (run it under xvfb-run where there is none).
#include "BenchPeelFeature.h"
#include "PeelTestScene.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}

int main(int argc, char* argv[])
{
  const int voxels = argc > 1 ? std::max(8, std::atoi(argv[1])) : 256;
  const int pixels = argc > 2 ? std::max(64, std::atoi(argv[2])) : 512;
  const int frames = argc > 3 ? std::max(3, std::atoi(argv[3])) : 21;
  const std::string selection = argc > 4 ? argv[4] : "";

  vtkNew<vtkPeelPhantomSource> phantom;
  phantom->SetDimensions(voxels, voxels, voxels);
  phantom->Update();
  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  const double half = (voxels - 1) / 2.0;

  vtkNew<vtkPeel> peel;
  peel->SetSurfacePoint(c[0], c[1] - 0.35 * a[1], c[2] + 0.93 * a[2]);
  peel->SetNormal(0.0, -0.45, 1.0);
  peel->SetHalfExtents(0.6 * half, 0.5 * half, 0.6 * half);
  peel->SetDepth(0.4 * half);
  peel->SetAngle(110.0);

  vtkNew<vtkVolumeProperty> property;
  vtkPeelTransferFunctionPresets::ApplyPhantom(property);

  // Four configurations on one camera path:
  //  0 stock mapper, original volume (the unit);
  //  1 peel mapper, peel at angle 0 (template work, nothing opened);
  //  2 peel mapper, peel at 110 degrees (the peeled scene);
  //  3 stock mapper on the CPU-deformed volume (the same peeled scene without
  //    template-aware sampling: what the peeled image costs by itself);
  //  4 peel mapper in Analytic mode at 110 degrees (no template texture);
  //  5 peel mapper with the thesis's binary region mask at 110 degrees
  //    (2 has smooth regions, the default);
  //  6 peel mapper at 110 degrees with a separate transfer function for the
  //    flap (thesis Fig. 5.2): the cost of the second lookup;
  //  7 peel mapper at 110 degrees, shading off, and 8 the stock mapper with
  //    shading off: the peel's cost without lighting (no gradients, no
  //    neighbour evaluations);
  //  9 peel mapper with 2 peels and 10 with 4 (vtkPeelVolumeMapper::
  //    AddPeel): the peel of 2 and peels of half its size elsewhere on the
  //    surface (left, right, front), all at 110 degrees;
  // 11 peel mapper with the peel of 2 curling (vtkPeel::
  //    SetTemplateTypeToCurl, curl fraction 0.5) at 110 degrees;
  // 12 peel mapper at 110 degrees with gradient opacity, 13 the stock
  //    mapper with it on the original volume and 14 on the CPU-peeled one;
  // 15 peel mapper at 110 degrees with jittering, 16 the stock mapper with
  //    it on the original volume and 17 on the CPU-peeled one;
  // 18 peel mapper at 110 degrees, maximum intensity projection, 19 the
  //    stock mapper projecting the original volume and 20 the CPU-peeled one;
  // 21 peel mapper at 110 degrees on the phantom turned 90 degrees about z
  //    by its direction matrix (patient space: the peel given in its
  //    physical coordinates), 22 the stock mapper on the axis-aligned
  //    phantom placed by a UserMatrix holding that direction and origin (the
  //    same world object; VTK 9.1's stock mapper misplaces the turned image
  //    itself) and 23 on the CPU-peeled axis-aligned phantom placed so;
  // 24 peel mapper at 110 degrees, minimum intensity projection, 25 the
  //    stock mapper projecting the original volume and 26 the CPU-peeled one
  //    with its material mask as the stock mapper's mask input (empty space
  //    left out, as the peel leaves it out); 27 to 29 the same for average
  //    intensity and 30 to 32 for additive blending;
  // 33 peel mapper at 110 degrees with a binary mask input (the half of the
  //    volume beyond a plane through the opening masked out), 34 the stock
  //    mapper with the mask on the original volume and 35 on the CPU-peeled
  //    one (vtkPeelDeformFilter reading the mask, its material mask as the
  //    stock mapper's);
  // from 36 on, three per feature under its own property and blend mode
  //    (BenchPeelFeature): the peel mapper at 110 degrees, the stock mapper
  //    on the original volume and on the CPU-peeled one: 36 to 38
  //    isosurface blending (the phantom's two lit surfaces,
  //    peeltest::PhantomIsosurfaces), 39 to 41 slice blending (a plane
  //    across the peel's axis, peeltest::PhantomSlice), 42 to 44 a 2D
  //    transfer function (vtkPeelTransferFunctionPresets::ApplyPhantom2D;
  //    the CPU-peeled volume decides region 3 by its visibility), 45 to 47
  //    two independent components (the phantom and its label overlay), 48
  //    to 50 RGBA colour data (MakeBenchFeatures).
  vtkNew<vtkPeel> closedPeel;
  closedPeel->SetSurfacePoint(peel->GetSurfacePoint());
  closedPeel->SetNormal(peel->GetNormal());
  closedPeel->SetHalfExtents(peel->GetHalfExtents());
  closedPeel->SetDepth(peel->GetDepth());
  closedPeel->SetAngle(0.0);
  vtkNew<vtkPeel> fixedPeel; // the CPU reference needs a fixed matrix
  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputConnection(phantom->GetOutputPort(0));
  deform->SetPeel(fixedPeel);
  deform->SetScalarOpacity(property->GetScalarOpacity());

  // The extra peels of configurations 9 and 10.
  vtkNew<vtkPeel> extraPeels[3];
  const double directions[3][3] = { { -1.0, -0.3, 0.3 }, { 1.0, -0.4, 0.2 }, { 0.0, -1.0, -0.2 } };
  for (int i = 0; i < 3; ++i)
  {
    const double* d = directions[i];
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    // The ellipsoid's point with outward normal d: c + a^2 d / |a d|.
    double an = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      an += a[axis] * a[axis] * d[axis] * d[axis] / (l * l);
    }
    an = std::sqrt(an);
    double p[3], n[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      p[axis] = c[axis] + a[axis] * a[axis] * d[axis] / (l * an);
      n[axis] = (p[axis] - c[axis]) / (a[axis] * a[axis]);
    }
    extraPeels[i]->SetSurfacePoint(p);
    extraPeels[i]->SetNormal(n);
    extraPeels[i]->SetHalfExtents(0.3 * half, 0.25 * half, 0.3 * half);
    extraPeels[i]->SetDepth(0.2 * half);
    extraPeels[i]->SetAngle(110.0);
  }

  vtkNew<vtkPeel> curlPeel;
  curlPeel->SetSurfacePoint(peel->GetSurfacePoint());
  curlPeel->SetNormal(peel->GetNormal());
  curlPeel->SetHalfExtents(peel->GetHalfExtents());
  curlPeel->SetDepth(peel->GetDepth());
  curlPeel->SetAngle(110.0);
  curlPeel->SetTemplateTypeToCurl();

  // Patient space: the direction R turns the phantom about its centre c,
  // so that its world box stays the original one; G = [R | c - R c].
  vtkNew<vtkImageData> turnedImage;
  turnedImage->ShallowCopy(phantom->GetOutput());
  turnedImage->SetDirectionMatrix(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  turnedImage->SetOrigin(c[0] + c[1], c[1] - c[0], 0.0);
  // G, as the phantom's origin is 0: grid space is index * spacing.
  const double turnRows[16] = { 0.0, -1.0, 0.0, c[0] + c[1], 1.0, 0.0, 0.0, c[1] - c[0], 0.0, 0.0,
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0 };
  vtkNew<vtkMatrix4x4> turn;
  turn->DeepCopy(turnRows);
  vtkNew<vtkPeel> turnedPeel;
  {
    const double* p = peel->GetSurfacePoint();
    const double* n = peel->GetNormal();
    const double p4[4] = { p[0], p[1], p[2], 1.0 };
    const double n4[4] = { n[0], n[1], n[2], 0.0 };
    double tp[4], tn[4];
    turn->MultiplyPoint(p4, tp);
    turn->MultiplyPoint(n4, tn);
    turnedPeel->SetSurfacePoint(tp);
    turnedPeel->SetNormal(tn);
  }
  turnedPeel->SetHalfExtents(peel->GetHalfExtents());
  turnedPeel->SetDepth(peel->GetDepth());
  turnedPeel->SetAngle(110.0);
  vtkNew<vtkPeel> turnedFixedPeel; // the turned peel in the phantom's own space
  vtkNew<vtkPeelDeformFilter> turnedDeform;
  turnedDeform->SetInputConnection(phantom->GetOutputPort(0));
  turnedDeform->SetPeel(turnedFixedPeel);
  turnedDeform->SetScalarOpacity(property->GetScalarOpacity());
  vtkNew<vtkMatrix4x4> unturn;
  vtkMatrix4x4::Invert(turn, unturn);
  auto followTurnedPeel = [&]()
  {
    vtkNew<vtkMatrix4x4> m;
    vtkMatrix4x4::Multiply4x4(unturn, turnedPeel->GetTemplateMatrix(), m);
    turnedFixedPeel->SetTemplateMatrix(m);
    turnedFixedPeel->SetOrientationModeToFixed();
    turnedFixedPeel->SetAngle(turnedPeel->GetAngle());
  };

  constexpr int Features = 5;
  constexpr int count = 36 + 3 * Features;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  vtkNew<vtkPeelVolumeMapper> closedMapper;
  closedMapper->SetPeel(closedPeel);
  vtkNew<vtkPeelVolumeMapper> peelMapper;
  peelMapper->SetPeel(peel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> deformedMapper;
  vtkNew<vtkPeelVolumeMapper> analyticMapper;
  analyticMapper->SetPeel(peel);
  analyticMapper->SetSamplingModeToAnalytic();
  vtkNew<vtkPeelVolumeMapper> binaryMapper;
  binaryMapper->SetPeel(peel);
  binaryMapper->SmoothRegionsOff();
  vtkNew<vtkPeelVolumeMapper> separateMapper;
  separateMapper->SetPeel(peel);
  vtkNew<vtkColorTransferFunction> peeledColor;
  vtkNew<vtkPiecewiseFunction> peeledOpacity;
  vtkPeelTransferFunctionPresets::FillPhantomPeeled(peeledColor, peeledOpacity);
  separateMapper->SetPeeledColor(peeledColor);
  separateMapper->SetPeeledScalarOpacity(peeledOpacity);
  vtkNew<vtkPeelVolumeMapper> unshadedMapper;
  unshadedMapper->SetPeel(peel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> unshadedStockMapper;
  vtkNew<vtkVolumeProperty> unshaded; // not DeepCopy: it adds a gradient opacity
  vtkPeelTransferFunctionPresets::ApplyPhantom(unshaded);
  unshaded->ShadeOff();
  vtkNew<vtkPeelVolumeMapper> twoPeelMapper;
  twoPeelMapper->AddPeel(peel);
  twoPeelMapper->AddPeel(extraPeels[0]);
  vtkNew<vtkPeelVolumeMapper> fourPeelMapper;
  fourPeelMapper->AddPeel(peel);
  for (auto& extra : extraPeels)
  {
    fourPeelMapper->AddPeel(extra);
  }
  vtkNew<vtkPeelVolumeMapper> curlMapper;
  curlMapper->SetPeel(curlPeel);
  // A gradient opacity that keeps boundaries, as 3D Slicer's presets carry.
  vtkNew<vtkVolumeProperty> gradientProperty;
  vtkPeelTransferFunctionPresets::ApplyPhantom(gradientProperty);
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0.0, 0.0);
  gradientOpacity->AddPoint(5.0, 0.05);
  gradientOpacity->AddPoint(25.0, 1.0);
  gradientOpacity->AddPoint(255.0, 1.0);
  gradientProperty->SetGradientOpacity(gradientOpacity);
  vtkNew<vtkPeelVolumeMapper> gradientMapper;
  gradientMapper->SetPeel(peel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> gradientStockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> gradientDeformedMapper;
  vtkNew<vtkPeelVolumeMapper> jitterMapper;
  jitterMapper->SetPeel(peel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> jitterStockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> jitterDeformedMapper;
  vtkNew<vtkPeelVolumeMapper> maximumMapper;
  maximumMapper->SetPeel(peel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> maximumStockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> maximumDeformedMapper;
  vtkNew<vtkPeelVolumeMapper> turnedMapper;
  turnedMapper->SetPeel(turnedPeel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> turnedStockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> turnedDeformedMapper;
  // The reductions that leave empty space out: for each, the peel mapper,
  // the stock mapper and the stock mapper on the CPU-peeled volume masked
  // by its material mask.
  vtkNew<vtkPeelVolumeMapper> reductionMappers[3];
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> reductionStockMappers[3];
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> reductionMaskedMappers[3];
  deform->GenerateMaterialMaskOn();
  // The CPU-peeled volume and its mask as the masked mappers draw them:
  // copies whose extents start at 0 (VTK's ray caster misplaces a mask
  // whose extent does not).
  vtkNew<vtkImageData> maskedVolume;
  vtkNew<vtkImageData> materialMask;
  auto copy = [](vtkPeelDeformFilter* from, vtkImageData* volume, vtkImageData* material)
  {
    volume->DeepCopy(from->GetOutput());
    material->DeepCopy(from->GetOutput());
    material->GetPointData()->SetActiveScalars("vtkPeelMaterialMask");
    peeltest::StartExtentAtZero(volume);
    peeltest::StartExtentAtZero(material);
  };
  auto copyMasked = [&]() { copy(deform, maskedVolume, materialMask); };
  // The binary mask input of 33 to 35: 1 up to a plane through the opening
  // (x below the phantom's centre plus a tenth of its semi-axis), 0 beyond.
  auto halfMask = peeltest::MaskBeyondX(phantom->GetOutput(), c[0] + 0.1 * a[0]);
  vtkNew<vtkPeelVolumeMapper> maskMapper;
  maskMapper->SetPeel(peel);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> maskStockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> maskDeformedMapper;
  vtkNew<vtkPeelDeformFilter> maskDeform;
  maskDeform->SetInputConnection(phantom->GetOutputPort(0));
  maskDeform->SetPeel(fixedPeel);
  maskDeform->SetScalarOpacity(property->GetScalarOpacity());
  maskDeform->SetBinaryMaskData(halfMask);
  maskDeform->GenerateMaterialMaskOn();
  vtkNew<vtkImageData> maskDeformedVolume;
  vtkNew<vtkImageData> maskDeformedMaterial;
  for (vtkGPUVolumeRayCastMapper* m : { static_cast<vtkGPUVolumeRayCastMapper*>(maskMapper),
         static_cast<vtkGPUVolumeRayCastMapper*>(maskStockMapper) })
  {
    m->SetMaskInput(halfMask);
    m->SetMaskTypeToBinary();
  }
  maskDeformedMapper->SetMaskInput(maskDeformedMaterial);
  maskDeformedMapper->SetMaskTypeToBinary();
  // The features of 36 on.
  const std::vector<std::unique_ptr<BenchPeelFeature>> features =
    MakeBenchFeatures(phantom, peel, fixedPeel);
  vtkOpenGLGPUVolumeRayCastMapper* mappers[count] = { stockMapper, closedMapper, peelMapper,
    deformedMapper, analyticMapper, binaryMapper, separateMapper, unshadedMapper,
    unshadedStockMapper, twoPeelMapper, fourPeelMapper, curlMapper, gradientMapper,
    gradientStockMapper, gradientDeformedMapper, jitterMapper, jitterStockMapper,
    jitterDeformedMapper, maximumMapper, maximumStockMapper, maximumDeformedMapper, turnedMapper,
    turnedStockMapper, turnedDeformedMapper, reductionMappers[0], reductionStockMappers[0],
    reductionMaskedMappers[0], reductionMappers[1], reductionStockMappers[1],
    reductionMaskedMappers[1], reductionMappers[2], reductionStockMappers[2],
    reductionMaskedMappers[2], maskMapper, maskStockMapper, maskDeformedMapper };
  for (int m = 36; m < count; ++m)
  {
    mappers[m] = features[(m - 36) / 3]->Mapper((m - 36) % 3);
  }
  const int reductionModes[3] = { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND,
    vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, vtkVolumeMapper::ADDITIVE_BLEND };
  for (int r = 0; r < 3; ++r)
  {
    reductionMappers[r]->SetPeel(peel);
    for (int m = 24 + 3 * r; m < 27 + 3 * r; ++m)
    {
      mappers[m]->SetBlendMode(reductionModes[r]);
    }
    reductionMaskedMappers[r]->SetMaskTypeToBinary();
    reductionMaskedMappers[r]->SetMaskInput(materialMask);
  }
  for (int m : { 15, 16, 17 })
  {
    mappers[m]->UseJitteringOn();
  }
  for (int m : { 18, 19, 20 })
  {
    mappers[m]->SetBlendModeToMaximumIntensity();
  }
  // The features' CPU-peeled volumes come from their own filters.
  const bool deformed[count] = { false, false, false, true, false, false, false, false, false,
    false, false, false, false, false, true, false, false, true, false, false, true, false, false,
    false, false, false, true, false, false, true, false, false, true, false, false, false };
  std::string names[count] = { "stock mapper, original volume", "peel mapper, angle 0",
    "peel mapper, angle 110", "stock mapper, CPU-peeled volume", "peel mapper, analytic, angle 110",
    "peel mapper, binary regions, 110", "peel mapper, 110, peel transfer fn",
    "peel mapper, 110, shading off", "stock mapper, shading off", "peel mapper, 2 peels, 110",
    "peel mapper, 4 peels, 110", "peel mapper, curling, 110", "peel mapper, 110, gradient opacity",
    "stock mapper, gradient opacity", "stock, CPU-peeled, gradient opacity",
    "peel mapper, 110, jittering", "stock mapper, jittering", "stock, CPU-peeled, jittering",
    "peel mapper, 110, maximum intensity", "stock mapper, maximum intensity",
    "stock, CPU-peeled, maximum intensity", "peel mapper, 110, turned image",
    "stock mapper, UserMatrix-placed", "stock, CPU-peeled, UserMatrix-placed",
    "peel mapper, 110, minimum intensity", "stock mapper, minimum intensity",
    "stock, CPU-peeled masked, minimum", "peel mapper, 110, average intensity",
    "stock mapper, average intensity", "stock, CPU-peeled masked, average",
    "peel mapper, 110, additive", "stock mapper, additive", "stock, CPU-peeled masked, additive",
    "peel mapper, 110, binary mask", "stock mapper, binary mask",
    "stock, CPU-peeled, binary mask" };
  for (int m = 36; m < count; ++m)
  {
    names[m] = features[(m - 36) / 3]->ConfigurationName((m - 36) % 3);
  }
  bool selected[count];
  for (int m = 0; m < count; ++m)
  {
    selected[m] = m == 0 || selection.empty() ||
      ("," + selection + ",").find("," + std::to_string(m) + ",") != std::string::npos;
  }
  vtkNew<vtkVolume> volumes[count];
  for (int m = 0; m < count; ++m)
  {
    mappers[m]->SetInputConnection(
      deformed[m] ? deform->GetOutputPort() : phantom->GetOutputPort(0));
    if (m == 21)
    {
      mappers[m]->SetInputData(turnedImage);
    }
    if (m == 23)
    {
      mappers[m]->SetInputConnection(turnedDeform->GetOutputPort());
    }
    if (m >= 24 && m < 33 && (m - 24) % 3 == 2)
    {
      mappers[m]->SetInputData(maskedVolume);
    }
    if (m == 35)
    {
      mappers[m]->SetInputData(maskDeformedVolume);
    }
    if (m >= 36)
    {
      BenchPeelFeature& feature = *features[(m - 36) / 3];
      mappers[m]->SetInputConnection(
        (m - 36) % 3 == 2 ? feature.Deform->GetOutputPort() : feature.Source->GetOutputPort(0));
      mappers[m]->SetBlendMode(feature.BlendMode);
    }
    mappers[m]->SetAutoAdjustSampleDistances(0);
    mappers[m]->SetSampleDistance(0.5);
    volumes[m]->SetMapper(mappers[m]);
    if (m == 22 || m == 23)
    {
      volumes[m]->SetUserMatrix(turn);
    }
    volumes[m]->SetProperty((m == 7 || m == 8) ? unshaded.Get()
        : (m >= 12 && m <= 14)                 ? gradientProperty.Get()
        : m >= 36                              ? features[(m - 36) / 3]->Property.Get()
                                               : property.Get());
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(pixels, pixels);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0], c[1] - 3.0 * voxels, c[2] + 2.0 * voxels);
  camera->SetViewUp(0, 0, 1);
  for (int m = 0; m < count; ++m)
  {
    renderer->AddVolume(volumes[m]);
  }
  auto show = [&](int m)
  {
    for (int other = 0; other < count; ++other)
    {
      volumes[other]->SetVisibility(other == m);
    }
  };
  show(0);
  renderer->ResetCamera();
  camera->Zoom(1.3);

  // Warm up all (shader builds and uploads are not frame time). The CPU
  // reference follows the view-dependent peel of the previous frame.
  show(2);
  window->Render();
  fixedPeel->SetTemplateMatrix(peel->GetTemplateMatrix());
  fixedPeel->SetOrientationModeToFixed();
  fixedPeel->SetAngle(peel->GetAngle());
  show(21);
  window->Render();
  followTurnedPeel();
  deform->Update();
  copyMasked();
  maskDeform->Update();
  copy(maskDeform, maskDeformedVolume, maskDeformedMaterial);
  for (auto& feature : features)
  {
    feature->Deform->Update();
  }
  for (int m = 0; m < count; ++m)
  {
    if (selected[m])
    {
      show(m);
      window->Render();
      window->Render();
    }
  }

  std::vector<double> times[count];
  for (int f = 0; f < frames; ++f)
  {
    for (int m = 0; m < count; ++m)
    {
      if (!selected[m])
      {
        continue;
      }
      show(m);
      if (deformed[m])
      {
        // Deform outside the timed frame: only its rendering is measured.
        fixedPeel->SetTemplateMatrix(peel->GetTemplateMatrix());
        deform->Update();
        if (m >= 24)
        {
          copyMasked();
        }
      }
      if (m == 35)
      {
        fixedPeel->SetTemplateMatrix(peel->GetTemplateMatrix());
        maskDeform->Update();
        copy(maskDeform, maskDeformedVolume, maskDeformedMaterial);
      }
      if (m >= 36 && (m - 36) % 3 == 2)
      {
        fixedPeel->SetTemplateMatrix(peel->GetTemplateMatrix());
        features[(m - 36) / 3]->Deform->Update();
      }
      if (m == 23)
      {
        followTurnedPeel();
        turnedDeform->Update();
      }
      const double start = vtkTimerLog::GetUniversalTime();
      window->Render();
      times[m].push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
    }
    camera->Azimuth(1.0); // a slow orbit: the peel follows the view
  }
  std::printf("%d^3 phantom, %dx%d, %d frames each, shading on, sample distance 0.5\n", voxels,
    pixels, pixels, frames);
  const double unit = Median(times[0]);
  for (int m = 0; m < count; ++m)
  {
    if (!selected[m])
    {
      continue;
    }
    const double median = Median(times[m]);
    std::printf("%-34s median %9.2f ms  ratio %.3f\n", names[m].c_str(), median, median / unit);
  }
  if (selected[2] && selected[3])
  {
    std::printf("peel at 110 vs the same peeled scene by the stock mapper: %.3f\n",
      Median(times[2]) / Median(times[3]));
  }
  if (selected[7] && selected[8])
  {
    std::printf(
      "shading off: peel at 110 vs the stock mapper: %.3f\n", Median(times[7]) / Median(times[8]));
  }
  for (int first = 12; first + 2 < count; first += 3)
  {
    if (selected[first] && selected[first + 1] && selected[first + 2])
    {
      std::printf(
        "%s: peel at 110 vs the stock mapper with it %.3f, vs its CPU-peeled scene %.3f\n",
        first == 12     ? "gradient opacity"
          : first == 15 ? "jittering"
          : first == 18 ? "maximum intensity"
          : first == 21 ? "turned image"
          : first == 24 ? "minimum intensity"
          : first == 27 ? "average intensity"
          : first == 30 ? "additive"
          : first == 33 ? "binary mask"
                        : features[(first - 36) / 3]->Name.c_str(),
        Median(times[first]) / Median(times[first + 1]),
        Median(times[first]) / Median(times[first + 2]));
    }
  }
  std::printf("shader builds (peel mapper, warm-up included): %lld\n",
    static_cast<long long>(peelMapper->GetNumberOfShaderBuilds()));
  return 0;
}
