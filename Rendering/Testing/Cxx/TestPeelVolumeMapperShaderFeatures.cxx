// A scene pays only for what it uses (docs/DESIGN.md §4.1): the generated fragment
// shader of each scene, reduced to the text its preprocessor keeps, holds
// the code of the features in use and none of the others:
//  - no peel: no peel code at all (the stock shader, see also
//    TestPeelVolumeMapperStock);
//  - a peel without a separate peel transfer function: no second lookup;
//  - the analytic mode: no template texture; smooth regions (the
//    default): no nearest-region fetch; binary regions: no region tests on
//    the source position;
//  - no shading and no gradient opacity: no gradient neighbours; no
//    gradient opacity: no gradient magnitude;
//  - composite blending: no reduction or isosurface code; maximum
//    intensity: no compositing and no gradient neighbours; isosurfaces:
//    the crossing test, no reduction's test; the slice: its sample
//    template-aware, no reduction's or isosurface's test;
//  - a 2D transfer function: its visibility table and the peeled gradient
//    cache; a 1D scene has no 2D code;
//  - no feature alignment (a mask set, or none): no mask fetch; with it,
//    the feature's sampler and fetches;
//  - one component: no code of several; several independent ones: every
//    component's gradient neighbours and the components' loop hooked;
//    dependent ones: the first component's neighbours.
// Each feature switched on must appear, so that the absence checks see the
// right text; each switch rebuilds the shader exactly once.
#include "PeelShaderRecorder.h"
#include "PeelTestCheck.h"
#include "PeelTestComponents.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"

#include <string>

namespace
{
using peeltest::Check;

bool Contains(const std::string& text, const char* what)
{
  return text.find(what) != std::string::npos;
}
}

int TestPeelVolumeMapperShaderFeatures(int, char*[])
{
  peeltest::Scene scene(peeltest::MakePhantom(32), 64, 64);
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  peeltest::ShaderRecorder recorder;
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, recorder.Command);
  peeltest::LookAt(scene.Renderer, scene.Phantom, 20.0, 30.0);
  const double up[3] = { 0.0, 0.0, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, up, 0.4);
  scene.Peel->SetAngle(100.0);

  vtkIdType builds = mapper->GetNumberOfShaderBuilds();
  // Renders twice (the render that builds a shader may not report it) and
  // returns the active text; checks how many builds it took.
  auto render = [&](vtkIdType expectedBuilds, const char* what)
  {
    recorder.Source.clear();
    scene.Window->Render();
    scene.Window->Render();
    const vtkIdType now = mapper->GetNumberOfShaderBuilds();
    Check(now - builds == expectedBuilds, what);
    builds = now;
    return peeltest::ActiveText(recorder.Source);
  };

  // No peel.
  mapper->SetPeel(nullptr);
  std::string text = render(1, "no peel: one (stock) shader build");
  Check(!recorder.Source.empty(), "the shader source was recorded");
  // (VTK's own shader speaks of depth peeling; PeelAway's names all start
  // with in_peel, g_peel, peel or PEEL_; the injected files say PeelAway.)
  for (const char* name : { "in_peel", "g_peel", "peelSample", "peelCompute", "PEEL_", "PeelAway" })
  {
    Check(!Contains(recorder.Source, name), std::string("no peel: no ") + name + " in the shader");
  }

  // The default peel: template mode, smooth regions, shading on, no
  // separate transfer function.
  mapper->SetPeel(scene.Peel);
  text = render(1, "peel on: one shader build");
  Check(Contains(text, "vec4 peelSampleVolume(") && Contains(text, "peelComputeGradient("),
    "peel: the sampling function and its gradient");
  Check(Contains(text, "texture3D(in_peelTemplate"), "template mode: the template fetch");
  Check(Contains(text, "int peelRegion(") && !Contains(text, "texelFetch(in_peelTemplate"),
    "smooth regions: region tests, no nearest-region fetch");
  Check(Contains(text, "!g_peelFast && needsGradient"), "shading: the gradient neighbours");
  Check(!Contains(text, "in_peelTransferFunction") && !Contains(text, "peelTransfer("),
    "no separate peel transfer function: no second lookup, no sampler");
  Check(!Contains(text, "peelComputeColor("), "no separate peel transfer function: stock colour");
  Check(!Contains(text, "Mask") && !Contains(text, "mask"), "no feature mask: no mask fetch");
  // Template-aware sampling only in the stretches near the boxes: the sample
  // loop is split into a copy of the stock body that fetches the volume
  // with the stock fetch, and one that calls the sampling function (the
  // macros are defined anew before each copy).
  {
    const size_t stock = text.find("#define PEEL_SAMPLE(p) peelStockSample(p)");
    const size_t peel = text.find("#define PEEL_SAMPLE(p) peelSampleVolume(p)");
    const std::string call = "scalar = PEEL_SAMPLE(g_dataPos);";
    const size_t first = text.find(call, stock == std::string::npos ? 0 : stock);
    const size_t second = first == std::string::npos ? first : text.find(call, first + 1);
    Check(stock != std::string::npos && peel != std::string::npos && stock < first &&
        first < peel && peel < second && second != std::string::npos &&
        text.find(call, second + 1) == std::string::npos,
      "peel: a stock copy of the sample loop's body, then a template-aware copy");
    Check(text.find("peelSampleVolume(g_dataPos)") == std::string::npos &&
        text.substr(stock, peel - stock).find("peelSampleVolume") == std::string::npos,
      "peel: the stock copy never calls the sampling function");
  }
  // The default shader's text, for the comparisons below.
  const std::string defaultText = text;

  // Moving the peel changes uniforms only.
  scene.Peel->SetAngle(60.0);
  scene.Peel->SetDepth(0.5 * scene.Peel->GetDepth());
  render(0, "angle and depth: no rebuild");

  // A separate transfer function for the flap.
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantomPeeled(color, opacity);
  mapper->SetPeeledColor(color);
  mapper->SetPeeledScalarOpacity(opacity);
  text = render(1, "separate transfer function: one build");
  Check(Contains(text, "uniform sampler2D in_peelTransferFunction;") &&
      Contains(text, "peelTransfer(scalar)") && Contains(text, "vec4 peelComputeColor("),
    "separate transfer function: its sampler and lookups");
  mapper->SetPeeledColor(nullptr);
  mapper->SetPeeledScalarOpacity(nullptr);
  text = render(1, "separate transfer function removed: one build");
  Check(!Contains(text, "in_peelTransferFunction") && text == defaultText,
    "separate transfer function removed: the shader as before");

  // Binary regions (the thesis's mask): the nearest region's fetch, no
  // region tests on the source position.
  mapper->SmoothRegionsOff();
  text = render(1, "binary regions: one build");
  Check(Contains(text, "texelFetch(in_peelTemplate") && !Contains(text, "int peelRegion("),
    "binary regions: the nearest region, no region tests on the source");
  mapper->SmoothRegionsOn();

  // The analytic mode: no template texture at all.
  mapper->SetSamplingModeToAnalytic();
  text = render(1, "analytic: one build");
  Check(!Contains(text, "in_peelTemplate;") && !Contains(text, "in_peelTemplate,"),
    "analytic: no template sampler, no template fetch");
  Check(Contains(text, "mat3(in_peelInverseRotation[k]) * u;"), "analytic: the exact inverse");
  mapper->SetSamplingModeToTemplate();
  text = render(1, "template again: one build");
  Check(text == defaultText, "template again: the same shader as before");

  // A feature mask alone changes nothing; aligned with the feature, the
  // shader reads the feature's field at the sample and at its source.
  mapper->SetFeatureMask(scene.Phantom->GetLabelOutput());
  mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  text = render(0, "feature mask, axis alignment: no rebuild");
  Check(text == defaultText, "feature mask, axis alignment: the shader as before");
  mapper->SetAlignmentToFeature();
  text = render(1, "feature alignment: one build");
  Check(Contains(text, "uniform sampler3D in_peelFeature;") &&
      Contains(text, "texture3D(in_peelFeature, m)") &&
      Contains(text, "peelFeatureDistance(displacedPos)"),
    "feature alignment: the feature's sampler and its fetches");
  scene.Peel->SetAngle(80.0);
  render(0, "feature alignment, angle: no rebuild");
  mapper->SetFeatureLabel(vtkPeelPhantomSource::Bone);
  render(0, "feature alignment, another label: no rebuild (a texture upload)");
  mapper->SetAlignmentToAxis();
  text = render(1, "axis alignment again: one build");
  Check(text == defaultText, "axis alignment again: the shader as before, no mask fetch");

  // No shading: no gradient neighbours.
  scene.Volume->GetProperty()->ShadeOff();
  text = render(1, "shading off: one build");
  Check(!Contains(text, "!g_peelFast && needsGradient") && !Contains(text, "#define PEEL_SHADE"),
    "no shading: no gradient neighbours");

  // Gradient opacity needs the peeled gradient, with its magnitude, also
  // without shading; shading alone needs no magnitude.
  Check(!Contains(defaultText, "magnitude / (0.25 * range)") &&
      !Contains(defaultText, "#define PEEL_GRADIENT_OPACITY"),
    "shading without gradient opacity: no gradient magnitude");
  vtkNew<vtkPiecewiseFunction> gradientOpacity;
  gradientOpacity->AddPoint(0.0, 0.0);
  gradientOpacity->AddPoint(30.0, 1.0);
  scene.Volume->GetProperty()->SetGradientOpacity(gradientOpacity);
  text = render(1, "gradient opacity: one build");
  Check(
    Contains(text, "!g_peelFast && needsGradient") && Contains(text, "magnitude / (0.25 * range)"),
    "gradient opacity: the gradient's neighbours and its magnitude");
  scene.Volume->GetProperty()->DisableGradientOpacityOn();
  text = render(1, "gradient opacity disabled: one build");
  Check(!Contains(text, "!g_peelFast && needsGradient") &&
      !Contains(text, "magnitude / (0.25 * range)"),
    "gradient opacity disabled, no shading: no gradient neighbours, no magnitude");

  // Maximum intensity: the reduction's test, no composite opacity lookup;
  // composite blending has no reduction code.
  Check(!Contains(defaultText, "PEEL_COUNTS(scalar)") &&
      !Contains(defaultText, "#define PEEL_REDUCTION"),
    "composite: no reduction code");
  scene.Volume->GetProperty()->ShadeOn();
  mapper->SetBlendModeToMaximumIntensity();
  text = render(1, "maximum intensity: one build");
  Check(Contains(text, "PEEL_COUNTS(scalar) && (l_maxValue.w < scalar.x") &&
      !Contains(text, "PEEL_OPACITY(scalar)") && !Contains(text, "!g_peelFast && needsGradient"),
    "maximum intensity: the reduction's test, no compositing, no gradient neighbours (the ray "
    "caster shades composite blending only)");
  // A binary mask input: read where each sample's value comes from (the
  // stock body's lookup at the unpeeled position replaced in both copies of
  // the loop); composite blending without one has no mask code.
  Check(!Contains(defaultText, "peelMaskAt") && !Contains(defaultText, "#define PEEL_BINARY_MASK"),
    "no mask: no mask code");
  mapper->SetBlendModeToComposite();
  vtkNew<vtkImageData> mask;
  mask->CopyStructure(scene.Phantom->GetOutput());
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  mask->GetPointData()->GetScalars()->Fill(1);
  mapper->SetMaskInput(mask);
  mapper->SetMaskTypeToBinary();
  text = render(1, "binary mask: one build");
  Check(Contains(text, "peelMaskAt(next).r <= 0.0") && Contains(text, "PEEL_MASK_VALUE") &&
      !Contains(text, "texture3D(in_mask, g_dataPos)"),
    "binary mask: read at the sample's source, not at the unpeeled position");
  mapper->SetMaskInput(nullptr);

  // The other reductions: each its own test, none of another's.
  const struct
  {
    int Mode;
    const char* Name;
    const char* Test;
  } reductions[] = {
    { vtkVolumeMapper::MINIMUM_INTENSITY_BLEND, "minimum intensity",
      "PEEL_COUNTS(scalar) && (l_minValue.w > scalar.x" },
    { vtkVolumeMapper::AVERAGE_INTENSITY_BLEND, "average intensity",
      "PEEL_COUNTS(scalar) && in_averageIPRange.x <= intensity" },
    { vtkVolumeMapper::ADDITIVE_BLEND, "additive", "(PEEL_COUNTS(scalar) ? opacity : 0.0)" },
  };
  for (const auto& reduction : reductions)
  {
    mapper->SetBlendMode(reduction.Mode);
    const std::string name = reduction.Name;
    text = render(1, (name + ": one build").c_str());
    int others = 0;
    for (const auto& other : reductions)
    {
      others += &other != &reduction && Contains(text, other.Test);
    }
    Check(Contains(text, reduction.Test) && others == 0 &&
        !Contains(text, "PEEL_COUNTS(scalar) && (l_maxValue.w") &&
        !Contains(text, "PEEL_OPACITY(scalar)") && !Contains(text, "!g_peelFast && needsGradient"),
      name + ": its own reduction's test, no other's, no compositing, no gradient neighbours");
  }
  // Isosurfaces: the crossing test on complete samples, which need their
  // gradient's neighbours when lit; no reduction's test, no compositing;
  // composite blending has no isosurface code.
  Check(
    !Contains(defaultText, "PEEL_ISO_COUNTS") && !Contains(defaultText, "#define PEEL_ISOSURFACE"),
    "composite: no isosurface code");
  mapper->SetBlendModeToIsoSurface();
  scene.Volume->GetProperty()->GetIsoSurfaceValues()->SetValue(0, 100.0);
  text = render(1, "isosurface: one build");
  // How many of the reductions' tests a shader's text has.
  auto reductionTests = [&reductions](const std::string& shader)
  {
    int found = Contains(shader, "PEEL_COUNTS(scalar) && (l_maxValue.w");
    for (const auto& reduction : reductions)
    {
      found += Contains(shader, reduction.Test);
    }
    return found;
  };
  Check(Contains(text, "if (!PEEL_ISO_COUNTS(scalar,") &&
      Contains(text, "else if (g_peelIsoFirst)") &&
      Contains(text, "!g_peelFast && needsGradient") && reductionTests(text) == 0 &&
      !Contains(text, "PEEL_OPACITY(scalar)") && !Contains(text, "#define PEEL_REDUCTION"),
    "isosurface: the crossing test on complete samples, lit by the gradient's neighbours, no "
    "reduction's test, no compositing");
  // The slice: its one sample template-aware, no reduction's or
  // isosurface's test; composite blending has no slice code.
  Check(!Contains(defaultText, "PEEL_SLICE_BEYOND") && !Contains(defaultText, "#define PEEL_SLICE"),
    "composite: no slice code");
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(scene.Phantom->GetOutput()->GetCenter());
  scene.Volume->GetProperty()->SetSliceFunction(plane);
  mapper->SetBlendModeToSlice();
  text = render(1, "slice: one build");
  Check(Contains(text, "if (PEEL_SLICE_BEYOND(scalar))") &&
      Contains(text, "float opacity = PEEL_SLICE_OPACITY(scalar);") &&
      Contains(text, "while (!g_exit || PEEL_HOLDS)") && reductionTests(text) == 0 &&
      !Contains(text, "PEEL_ISO_COUNTS") && !Contains(text, "PEEL_OPACITY(scalar)"),
    "slice: its one sample template-aware, no reduction's or isosurface's test, no compositing");

  // A 2D transfer function: the visibility table and the peel's gradient
  // cache, the stock cache only in the stock copy; a 1D scene has neither.
  Check(!Contains(defaultText, "in_peelVisibility") &&
      !Contains(defaultText, "#define PEEL_TRANSFER_2D") &&
      !Contains(defaultText, "PEEL_PRECOMPUTE_GRADIENT"),
    "1D transfer function: no 2D code");
  mapper->SetBlendModeToComposite();
  double range[2];
  scene.Phantom->GetOutput()->GetScalarRange(range);
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(scene.Volume->GetProperty(), range);
  text = render(1, "2D transfer function: one build");
  const std::string stockCache =
    "g_gradients_0[0] = computeGradient(g_dataPos, 0, in_volume[0], 0)";
  Check(Contains(text, "uniform sampler2D in_peelVisibility;") &&
      Contains(text, "PEEL_PRECOMPUTE_GRADIENT;") &&
      Contains(text, "g_gradients_0[0] = peelComputeGradient(") &&
      text.find(stockCache) == text.rfind(stockCache),
    "2D transfer function: the visibility table, the peeled gradient cache, the stock cache once");
  scene.Volume->GetProperty()->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  text = render(1, "back to the 1D transfer function: one build");
  Check(!Contains(text, "in_peelVisibility") && !Contains(text, "PEEL_PRECOMPUTE_GRADIENT"),
    "back to 1D: no 2D code");

  // Several independent components: every component's gradient
  // neighbours and the components' loop hooked; dependent ones are lit by
  // their first component; one component has neither.
  Check(!Contains(text, "mat3x4 g_peelForward") && !Contains(text, "PEEL_COMPONENTS_BEGIN") &&
      !Contains(text, "#define PEEL_INDEPENDENT"),
    "one component: no code of several");
  vtkVolumeProperty* property = scene.Volume->GetProperty();
  auto overlay = peeltest::MakeComponents(scene.Phantom, peeltest::LabelOverlay);
  mapper->SetInputConnection(overlay->GetOutputPort());
  peeltest::ApplyComponents(property, peeltest::LabelOverlay);
  text = render(1, "two independent components: one build");
  Check(Contains(text, "#define PEEL_COMPONENTS 2") && Contains(text, "mat3x4 g_peelForward") &&
      Contains(text, "float totalAlpha = PEEL_COMPONENTS_BEGIN(scalar);") &&
      Contains(text, "color[i][3] = PEEL_COMPONENT_OPACITY(scalar, i);"),
    "two independent components: every component's neighbours, the components' loop hooked");
  mapper->SetBlendModeToMaximumIntensity();
  text = render(1, "two independent components, maximum intensity: one build");
  Check(Contains(text, "bool peelCounts = PEEL_COUNTS(scalar);") &&
      Contains(text, "if (peelCounts && (l_maxValue[i] < scalar[i] || l_firstValue))") &&
      Contains(text, "l_firstValue = !peelCounts;") &&
      !Contains(text, "PEEL_COMPONENTS_BEGIN(scalar)"),
    "two independent components, maximum intensity: whether a sample takes part, decided once");
  mapper->SetBlendModeToComposite();
  property->IndependentComponentsOff();
  text = render(1, "luminance and alpha: one build");
  Check(!Contains(text, "mat3x4 g_peelForward") && !Contains(text, "#define PEEL_INDEPENDENT") &&
      !Contains(text, "PEEL_COMPONENTS_BEGIN") &&
      Contains(text, "g_srcColor.a = PEEL_OPACITY(scalar);"),
    "dependent components: the first component's neighbours, the one opacity lookup");
  mapper->SetInputConnection(scene.Phantom->GetOutputPort(0));
  vtkPeelTransferFunctionPresets::ApplyPhantom(property);
  property->IndependentComponentsOn();
  text = render(1, "one component again: one build");
  Check(!Contains(text, "mat3x4 g_peelForward") && Contains(text, "#define PEEL_COMPONENTS 1"),
    "one component again: no code of several");
  return peeltest::Result();
}
