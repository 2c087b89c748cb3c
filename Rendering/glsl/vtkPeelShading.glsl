//PeelAway fills: inserted after the ray caster's last declaration tag
// (raw template), after vtkPeelSampling.glsl. Replaces the main loop's
// opacity lookup and, with a separate peel transfer function, its colour
// lookup: empty samples are transparent, flap material may use its own
// colour and opacity (thesis Fig. 5.2); and moves the evaluation sequence
// on for every blend mode (peelMoveOn), with the tests the reductions, the
// isosurfaces and the slice call.

#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
// in_peelTransferFunction (sampler2D): colour and unit-distance opacity of
// flap material over the volume's scalar range, a custom uniform.
vec4 peelTransfer(vec4 scalar)
{
  return texture2D(in_peelTransferFunction, vec2(scalar.w, 0.0));
}
#endif

// The opacity of a value of the material of the sample that
// peelSampleVolume just evaluated (its source): with a separate peel
// transfer function, displaced material takes the peel's.
float peelMaterialOpacity(vec4 scalar)
{
  // Both lookups, then a select: no fetch behind a branch (see
  // vtkPeelSampling.glsl).
  float stock = peelValueOpacity(scalar);
#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
  // The table holds unit-distance opacity; correct it for the step as the
  // ray caster's own opacity table does.
  float alpha = peelTransfer(scalar).a;
  float peeled = 1.0 - pow(1.0 - alpha, in_sampleDistance / in_peelOpacityUnitDistance);
  return g_peelSource == 1 ? peeled : stock;
#else
  return stock;
#endif
}

// The opacity of the value that peelSampleVolume just evaluated: 0 where
// it is empty.
float peelLookupOpacity(vec4 scalar)
{
  return g_peelSource == 2 ? 0.0 : peelMaterialOpacity(scalar);
}

// The opacity that decides, before the sample is complete, whether its
// value can be seen: whether a region-3 flap value shows and whether the
// sample needs its neighbours. Under a 1D transfer function it is the
// value's opacity. Under a 2D one the opacity waits for the gradient, so a
// value can be seen where some gradient magnitude gives it opacity
// (in_peelVisibility: the table's column maxima, the rule
// vtkPeelTransferFunction2D gives vtkPeelDeformFilter); flap material with
// a separate transfer function takes that function's opacity.
float peelVisibleOpacity(vec4 scalar)
{
#ifdef PEEL_TRANSFER_2D
  float visible = texture2D(in_peelVisibility, vec2(scalar.w, 0.5)).r;
#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
  visible = g_peelSource == 1 ? peelTransfer(scalar).a : visible;
#endif
  return g_peelSource == 2 ? 0.0 : visible;
#else
  return peelLookupOpacity(scalar);
#endif
}

// Moves the evaluation sequence on after an evaluation whose value has this
// opacity: the opacity decides whether a region-3 flap value is visible,
// needsGradient whether a sample near a boundary needs its neighbours.
// Returns whether the sample is complete (g_peelAdvance: the ray advances);
// it is not while a point still descends through the peels.
bool peelMoveOn(float opacity, bool needsGradient)
{
  int phase = g_peelPhase;
#if PEEL_COUNT > 1
  bool pending = g_peelContinue;
#else
  const bool pending = false; // one peel: every point is evaluated at once
#endif
  // Region 3 shows the flap only where the transfer function that draws it
  // gives it opacity, else what lies below: the point is evaluated again
  // with the deepest region-3 stage of its descent taken as region 0 (the
  // stages below it decided afresh), until something shows or no such stage
  // is left, the order in which vtkPeelMath::SamplePeeledStack tries them.
  int layered = g_peelLayered;
  bool retry = !pending && phase != 7 && opacity == 0.0 && layered != 0;
#if PEEL_COUNT > 1
  int lowest = layered & (-layered);
  int forced = retry ? ((g_peelForced | lowest) & ~(lowest - 1)) : g_peelForced;
#else
  int forced = retry ? 1 : g_peelForced;
#endif
  // Whether this iteration finished evaluating its point.
  bool evaluated = !pending && !retry;
#if defined(PEEL_SHADE) || defined(PEEL_GRADIENT_OPACITY)
  // Lighting and gradient opacity both need the gradient of the peeled field.
  bool neighbours = phase == 0 && evaluated && !g_peelFast && needsGradient;
#else
  bool neighbours = false;
#endif
  if (phase >= 1 && phase <= 6 && evaluated)
  {
    int axis = (phase + 2) - 3 * ((phase + 2) / 3);
    if (phase <= 3)
    {
      g_peelForward[axis] = g_peelValue;
    }
    else
    {
      g_peelBackward[axis] = g_peelValue;
    }
  }
  bool complete = evaluated && ((phase == 0 && !neighbours) || phase == 7);
  g_peelPhase = evaluated ? (complete ? 0 : phase + 1) : phase;
  g_peelForced = evaluated ? 0 : forced;
  g_peelNewPoint = evaluated;
#if PEEL_COUNT > 1
  g_peelContinue = pending;
#endif
  g_peelAdvance = complete ? 1.0 : 0.0;
#ifdef PEEL_TRANSFER_2D
  // The ray caster's gradient cache, which its 2D opacity, colour and
  // lighting read: the peeled field's gradient once the sample is complete.
  g_gradients_0[0] = peelComputeGradient(g_dataPos, 0, in_volume[0], 0);
#endif
  return complete;
}

// Replaces the main loop's computeOpacity(scalar) in composite blending:
// an opaque sample near a boundary needs its neighbours, and nothing is
// composited (opacity 0) until the sample is complete.
float peelComputeOpacity(vec4 scalar)
{
#ifdef PEEL_TRANSFER_2D
  // Seen under some gradient: the sample needs its gradient, then its
  // opacity is the table's at that gradient. A value the rule does not
  // show is not drawn (its gradient was not completed).
  float visible = peelVisibleOpacity(scalar);
  bool complete = peelMoveOn(visible, visible > 0.0);
  return (complete && visible > 0.0) ? peelLookupOpacity(scalar) : 0.0;
#else
  float opacity = peelLookupOpacity(scalar);
  return peelMoveOn(opacity, opacity > 0.0) ? opacity : 0.0;
#endif
}

#ifdef PEEL_INDEPENDENT
// Composite blending with independent components composites each
// component by its own transfer function in a loop: the sample moves on
// once, before that loop (replacing the start of its total opacity, 0),
// and each component's opacity is 0 until the sample is complete.
float peelComponentsBegin(vec4 scalar)
{
  float opacity = peelLookupOpacity(scalar);
  peelMoveOn(opacity, opacity > 0.0);
  return 0.0;
}

float peelComponentOpacity(vec4 scalar, int i)
{
  return (g_peelAdvance > 0.0 && g_peelSource != 2) ? computeOpacity(scalar, i) : 0.0;
}
#endif

#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
// Replaces computeColor(scalar, opacity): the colour from the table of the
// sample's material, lit once.
vec4 peelComputeColor(vec4 scalar, float opacity)
{
#ifdef PEEL_TRANSFER_2D
  vec3 stock = texture2D(in_transfer2D_0[0], vec2(scalar.w, g_gradients_0[0].w)).xyz;
#else
  vec3 stock = texture2D(in_colorTransferFunc_0[0], vec2(scalar.w, 0.0)).xyz;
#endif
  vec3 peeled = peelTransfer(scalar).rgb;
  vec4 color = vec4(g_peelSource == 1 ? peeled : stock, opacity);
  // As the stock computeColor: computeLighting shades or passes through.
  return clamp(computeLighting(color, 0, 0.0), 0.0, 1.0);
}
#endif

#ifdef PEEL_REDUCTION
// The reductions (maximum, minimum, average, additive) call these instead
// of compositing: a sample takes part once it is complete, and never where
// it is empty (the cut, the vacated region, outside the volume), so empty
// space is never the maximum or the minimum, is not counted in the average
// and adds nothing, as the stock ray caster leaves out samples that its
// mask input masks out. A ray beside the volume on which no sample takes
// part draws nothing (g_peelCounted), as the stock ray caster draws nothing
// there.
// The evaluation moves on as in composite blending: a region-3 flap shows
// where the scalar opacity gives its value opacity, as vtkPeelDeformFilter
// decides with the same function.
bool peelSampleCounts(vec4 scalar)
{
  float opacity = peelVisibleOpacity(scalar);
  bool counts = peelMoveOn(opacity, opacity > 0.0) && g_peelSource != 2;
  g_peelCounted = g_peelCounted || counts;
  return counts;
}

bool peelStockCounts()
{
  bool counts = g_peelSource != 2;
  g_peelCounted = g_peelCounted || counts;
  return counts;
}
#endif

#ifdef PEEL_ISOSURFACE
// Isosurface blending calls these before its crossing test: a sample takes
// part once it is complete, and the ray's first sample that takes part
// starts its state (g_peelIsoFirst: the stock ray's test for its first
// step). Empty material inside the volume (the cut, the vacated region)
// takes part with the empty value, so that a surface cut open is closed
// by the cut's face, as a clipped solid, and as the stock ray caster draws
// vtkPeelDeformFilter's output; empty space beyond the volume takes no
// part, as the stock ray never samples there, so the volume's own faces
// draw no surface. A sample that crosses an isovalue (crosses) needs its
// gradient, for the surface's shading; a region-3 flap shows where the
// scalar opacity gives its value opacity, as in the other modes.
bool g_peelIsoFirst = false;

bool peelIsoSampleCounts(vec4 scalar, bool crosses)
{
  float opacity = peelVisibleOpacity(scalar);
  bool complete = peelMoveOn(opacity, crosses);
  bool beyond = g_peelSource == 2 &&
    (g_currentT < g_peelVolumeSpan.x || g_currentT > g_peelVolumeSpan.y) && !peelIsFirstSample();
  bool counts = complete && !beyond;
  g_peelIsoFirst = counts && !g_peelCounted;
  g_peelCounted = g_peelCounted || counts;
  return counts;
}

bool peelIsoStockCounts()
{
  bool counts = g_peelSource != 2;
  g_peelIsoFirst = counts && !g_peelCounted;
  g_peelCounted = g_peelCounted || counts;
  return counts;
}
#endif

#ifdef PEEL_SLICE
// Slice blending samples once, where the ray meets the plane: that sample
// is template-aware, so the slice shows the peeled field (nothing in the
// cut and the vacated region, the flap where it crosses the plane, beside
// the volume too). Until it is complete the ray loop goes on
// (g_peelHold), whatever the stock body decided, and nothing is drawn;
// once complete, a point beyond the volume with nothing there draws no
// fragment, as the stock ray caster draws none beyond its volume.
bool g_peelHold = false;

bool peelSliceBeyond(vec4 scalar)
{
  float opacity = peelVisibleOpacity(scalar);
  bool complete = peelMoveOn(opacity, opacity > 0.0);
  g_peelHold = !complete;
  return complete && g_peelSource == 2 && peelOutsideVolume(g_dataPos);
}

float peelSliceOpacity(vec4 scalar)
{
  return g_peelAdvance > 0.0 ? peelLookupOpacity(scalar) : 0.0;
}
#endif
