#include "vtkPeelBlendHooks.h"

#include "vtkVolumeMapper.h"

//------------------------------------------------------------------------------
void vtkPeelBlendHooks::Append(
  const vtkPeelShaderInjector::Configuration& c, std::vector<vtkPeelShaderInjector::Replacement>& r)
{
  const bool composite = c.BlendMode == vtkVolumeMapper::COMPOSITE_BLEND;
  const bool slice = c.BlendMode == vtkVolumeMapper::SLICE_BLEND;
  if (composite && c.Components > 1 && c.IndependentComponents)
  {
    // Each component is composited by its own transfer function in a loop:
    // the sample moves on once, where the loop's total opacity starts, and
    // each component's opacity waits for it (vtkPeelShading.glsl).
    r.push_back({ "the components' total opacity", "float totalAlpha = 0.0;", false,
      "float totalAlpha = PEEL_COMPONENTS_BEGIN(scalar);", true });
    r.push_back({ "the component's opacity lookup", "color[i][3] = computeOpacity(scalar, i);",
      false, "color[i][3] = PEEL_COMPONENT_OPACITY(scalar, i);", true });
  }
  else if (composite)
  {
    r.push_back({ "the opacity lookup", "g_srcColor.a = computeOpacity(scalar);", false,
      "g_srcColor.a = PEEL_OPACITY(scalar);", true });
  }
  // The reductions (maximum, minimum, average, additive): each sample takes
  // part only once complete and where not empty (PEEL_COUNTS,
  // vtkPeelShading.glsl). A ray that meets the volume draws what the stock
  // ray caster draws for it with the empty samples masked out; one beside
  // the volume on which no sample took part draws nothing, as the stock ray
  // caster draws no fragment there. With several components the ray caster
  // reduces each in a loop of its own (independent components) or by the
  // last one (dependent): whether the sample takes part is decided once,
  // where its components are scaled, and every test reads that.
  const bool several = c.Components > 1;
  const bool independent = several && c.IndependentComponents;
  const std::string counts = several ? "peelCounts" : "PEEL_COUNTS(scalar)";
  const bool reduction = c.BlendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    c.BlendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND ||
    c.BlendMode == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND ||
    c.BlendMode == vtkVolumeMapper::ADDITIVE_BLEND;
  if (several && reduction)
  {
    const std::string scale = "scalar = scalar * in_volume_scale[0] + in_volume_bias[0];";
    r.push_back({ "the components' scale", scale, false,
      scale + "\n      bool peelCounts = PEEL_COUNTS(scalar);", true });
  }
  // The maximum and the minimum start from the first sample that takes
  // part (the ray caster's test for independent components' minimum keeps
  // the larger value, and only its start makes it a reduction of the ray's
  // samples).
  if (several &&
    (c.BlendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      c.BlendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND))
  {
    r.push_back({ "the reduction's start", "l_firstValue = false;", false,
      "l_firstValue = !peelCounts;", true });
  }
  // "if (condition)" -> "if (counts && (condition))".
  auto test = [&](const char* name, const std::string& condition)
  {
    r.push_back({ name, "if (" + condition + ")", false,
      "if (" + counts + " && (" + condition + "))", true });
  };
  switch (c.BlendMode)
  {
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      test("the maximum's test",
        independent ? "l_maxValue[i] < scalar[i] || l_firstValue"
          : several ? "l_maxValue.w < scalar.w || l_firstValue"
                    : "l_maxValue.w < scalar.x || l_firstValue");
      break;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      // (The ray caster's test for independent components keeps the
      // larger value; the peel leaves its rule as it is.)
      test("the minimum's test",
        independent ? "l_minValue[i] < scalar[i] || l_firstValue"
          : several ? "l_minValue.w > scalar.w || l_firstValue"
                    : "l_minValue.w > scalar.x || l_firstValue");
      break;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      r.push_back({ "the average's test", "if (in_averageIPRange.x <= intensity &&", false,
        "if (" + counts + " && in_averageIPRange.x <= intensity &&", true });
      break;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      // Under a 2D transfer function the opacity is looked up once the
      // sample counts, at the gradient that completing it computed.
      if (independent)
      {
        r.push_back(
          { "the sum's term", "l_sumValue[i] = l_sumValue[i] + opacity * scalar[i];", false,
            "l_sumValue[i] = l_sumValue[i] + (peelCounts ? opacity : 0.0) * scalar[i];", true });
        break;
      }
      r.push_back({ "the sum's term", "l_sumValue.x = l_sumValue.x + opacity * scalar.x;", false,
        c.TransferFunction2D
          ? "l_sumValue.x = l_sumValue.x + (PEEL_COUNTS(scalar) ? computeOpacity(scalar) : 0.0) * "
            "scalar.x;"
          : "l_sumValue.x = l_sumValue.x + (" + counts + " ? opacity : 0.0) * scalar.x;",
        true });
      break;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      // The crossing test runs on complete samples that take part
      // (vtkPeelShading.glsl), and the state starts at the first of them:
      // the stock test for it, the first step, is not the first sample where
      // the ray starts before the volume. Whether the sample crosses an
      // isovalue decides whether it needs its gradient.
      r.push_back({ "the isosurface's first step", "if (g_currentT == 0)", false,
        "if (!PEEL_ISO_COUNTS(scalar,\n"
        "      scalar[maxComp] < l_normValues[clamp(l_initialIndex, 0, l_normValues.length() - 2)] "
        "||\n"
        "      scalar[maxComp] > l_normValues[clamp(l_initialIndex, 0, l_normValues.length() - 2) "
        "+ 1]))\n"
        "    {\n    }\n    else if (g_peelIsoFirst)",
        true });
      if (c.SeparateTransferFunction)
      {
        r.push_back({ "the isosurface's opacity", "g_srcColor.a = computeOpacity(vs ", false,
          "g_srcColor.a = PEEL_ISO_OPACITY(vs ", true });
        r.push_back({ "the isosurface's colour", "g_srcColor = computeColor(vs, g_srcColor.a ",
          false, "g_srcColor = PEEL_COLOR(vs, g_srcColor.a ", true });
      }
      break;
    case vtkVolumeMapper::SLICE_BLEND:
      // The slice's one sample, where the ray meets the plane, is
      // template-aware: the stock test for a point beyond the volume (which
      // then draws nothing) becomes the peel's, once the sample is complete,
      // and nothing is drawn until then (vtkPeelShading.glsl).
      r.push_back({ "the slice's volume test",
        "if (any(greaterThan(g_dataPos, vec3(1.0))) || any(lessThan(g_dataPos, vec3(0.0))))", false,
        "if (PEEL_SLICE_BEYOND(scalar))", true });
      r.push_back({ "the slice's opacity", "float opacity = computeOpacity(scalar);", false,
        "float opacity = PEEL_SLICE_OPACITY(scalar);", true });
      if (c.SeparateTransferFunction)
      {
        r.push_back({ "the slice's colour", "g_fragColor = computeColor(scalar, opacity);", false,
          "g_fragColor = PEEL_COLOR(scalar, opacity);", true });
      }
      break;
    default:
      break;
  }
  // A ray on which no sample took part draws nothing (the slice decides
  // that itself, from its one sample).
  if (!composite && !slice)
  {
    r.push_back({ "the reduction's end", "//VTK::Shading::Exit", true,
      "//VTK::Shading::Exit\n  if (!g_peelCounted && !g_peelInVolume)\n  {\n    discard;\n  }\n",
      false });
  }
  if (c.SeparateTransferFunction && composite)
  {
    r.push_back({ "the colour lookup", "g_srcColor = computeColor(scalar, g_srcColor.a);", false,
      "g_srcColor = PEEL_COLOR(scalar, g_srcColor.a);", true });
  }
}
