//PeelAway fills: replaces the ray caster's sample loop in castRay() (raw
// template, "/// For all samples along the ray" to the loop's closing
// brace), after vtkPeelRayInit.glsl. Each //PeelAway::RayBody below is the
// stock loop's body, verbatim (its VTK:: tags are substituted by the mapper
// afterwards), so the samples of both loops are the stock ray caster's.
//
// Template-aware sampling runs only where a template can decide anything:
// in the stretches of the ray inside a template box widened by the
// gradient's reach. Between them the stock body samples the volume. The two
// are separate loops, not one loop with a branch, because rasterisers that
// run SIMD lanes under masks (llvmpipe) execute the code behind a branch
// whether or not a lane takes it, while a loop ends when all its lanes are
// done: a sample outside every stretch then costs what a stock sample costs.
// Which sampling function a copy of the body calls is chosen by the macros
// PEEL_SAMPLE, PEEL_OPACITY, PEEL_COLOR, PEEL_ADVANCE, (the reductions)
// PEEL_COUNTS, (isosurfaces) PEEL_ISO_COUNTS and PEEL_ISO_OPACITY, (the
// slice) PEEL_SLICE_BEYOND and PEEL_SLICE_OPACITY, (a binary mask)
// PEEL_MASK_VALUE, (a 2D transfer function) PEEL_PRECOMPUTE_GRADIENT and
// (independent components) PEEL_COMPONENTS_BEGIN and
// PEEL_COMPONENT_OPACITY, which the mapper's generated code calls (vtkPeelShaderInjector puts them there) and
// which are defined anew before each copy.
//
// A copy of the body ends the ray by "break" (left the ray box, opaque, or
// the depth buffer); the loops' own end of a stretch is told apart by
// peelStretchOver. The slice's body ends the ray after its one sample, and
// the template-aware loop goes on while that sample is incomplete
// (PEEL_HOLDS).
#ifdef PEEL_SLICE
#define PEEL_HOLDS g_peelHold
#else
#define PEEL_HOLDS false
#endif
  /// For all samples along the ray
  while (!g_exit)
  {
    vec2 peelStretch = peelNextStretch(g_currentT);
#ifdef PEEL_SLICE
    // The slice's one sample is always template-aware.
    peelStretch = vec2(g_currentT, 3.0e38);
#endif

    // Stock samples until the next stretch or the volume's end (empty
    // outside the volume, decided from the ray's interval; the stock ray's
    // first sample is taken even past that end, as the stock ray caster
    // takes it).
    g_peelNear = false;
#define PEEL_SAMPLE(p) peelStockSample(p)
#define PEEL_OPACITY(s) peelStockOpacity(s)
#define PEEL_COLOR(s, a) computeColor(s, a)
#define PEEL_ADVANCE 1.0
#define PEEL_COUNTS(s) peelStockCounts()
#ifdef PEEL_ISOSURFACE
#define PEEL_ISO_COUNTS(s, crosses) peelIsoStockCounts()
#define PEEL_ISO_OPACITY(v) computeOpacity(v)
#endif
#ifdef PEEL_SLICE
#define PEEL_SLICE_BEYOND(s) (any(greaterThan(g_dataPos, vec3(1.0))) || any(lessThan(g_dataPos, vec3(0.0))))
#define PEEL_SLICE_OPACITY(s) computeOpacity(s)
#endif
#ifdef PEEL_BINARY_MASK
#define PEEL_MASK_VALUE peelMaskAt(g_dataPos)
#endif
#ifdef PEEL_TRANSFER_2D
#define PEEL_PRECOMPUTE_GRADIENT g_gradients_0[0] = computeGradient(g_dataPos, 0, in_volume[0], 0)
#endif
#ifdef PEEL_INDEPENDENT
#define PEEL_COMPONENTS_BEGIN(s) 0.0
#define PEEL_COMPONENT_OPACITY(s, i) peelStockComponentOpacity(s, i)
#endif
    bool peelStretchOver = false;
    while (!g_exit)
    {
      if (g_currentT >= peelStretch.x || (g_currentT > g_peelVolumeSpan.y && !peelIsFirstSample()))
      {
        peelStretchOver = true;
        break;
      }
//PeelAway::RayBody
    }
    g_exit = g_exit || !peelStretchOver || peelStretch.x > peelStretch.y;

    // Over the empty stretch before it (beyond the volume), in whole steps
    // so that samples stay on the lattice; the depth buffer may end the ray
    // there.
    float peelJump = g_exit ? 0.0 : max(floor(peelStretch.x - g_currentT), 0.0);
    g_dataPos += peelJump * g_dirStep;
    g_currentT += peelJump;
    g_exit = g_exit || g_currentT > g_terminatePointMax;

    // Template-aware samples through the stretch (a sample that needs
    // further evaluations holds the ray: PEEL_ADVANCE is 0 meanwhile).
#undef PEEL_SAMPLE
#undef PEEL_OPACITY
#undef PEEL_COLOR
#undef PEEL_ADVANCE
#undef PEEL_COUNTS
#ifdef PEEL_ISOSURFACE
#undef PEEL_ISO_COUNTS
#undef PEEL_ISO_OPACITY
#endif
#ifdef PEEL_SLICE
#undef PEEL_SLICE_BEYOND
#undef PEEL_SLICE_OPACITY
#endif
#ifdef PEEL_BINARY_MASK
#undef PEEL_MASK_VALUE
#endif
#ifdef PEEL_TRANSFER_2D
#undef PEEL_PRECOMPUTE_GRADIENT
#endif
#ifdef PEEL_INDEPENDENT
#undef PEEL_COMPONENTS_BEGIN
#undef PEEL_COMPONENT_OPACITY
#endif
#define PEEL_SAMPLE(p) peelSampleVolume(p)
#define PEEL_OPACITY(s) peelComputeOpacity(s)
#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
#define PEEL_COLOR(s, a) peelComputeColor(s, a)
#else
#define PEEL_COLOR(s, a) computeColor(s, a)
#endif
#define PEEL_ADVANCE g_peelAdvance
#define PEEL_COUNTS(s) peelSampleCounts(s)
#ifdef PEEL_ISOSURFACE
#define PEEL_ISO_COUNTS(s, crosses) peelIsoSampleCounts(s, crosses)
#define PEEL_ISO_OPACITY(v) peelMaterialOpacity(v)
#endif
#ifdef PEEL_SLICE
#define PEEL_SLICE_BEYOND(s) peelSliceBeyond(s)
#define PEEL_SLICE_OPACITY(s) peelSliceOpacity(s)
#endif
#ifdef PEEL_BINARY_MASK
#define PEEL_MASK_VALUE vec4(1.0)
#endif
#ifdef PEEL_TRANSFER_2D
#define PEEL_PRECOMPUTE_GRADIENT
#endif
#ifdef PEEL_INDEPENDENT
#define PEEL_COMPONENTS_BEGIN(s) peelComponentsBegin(s)
#define PEEL_COMPONENT_OPACITY(s, i) peelComponentOpacity(s, i)
#endif
    peelStretchOver = false;
    while (!g_exit || PEEL_HOLDS)
    {
      if (g_currentT > peelStretch.y)
      {
        peelStretchOver = true;
        break;
      }
//PeelAway::RayBody
    }
    g_exit = g_exit || !peelStretchOver;
#undef PEEL_SAMPLE
#undef PEEL_OPACITY
#undef PEEL_COLOR
#undef PEEL_ADVANCE
#undef PEEL_COUNTS
#ifdef PEEL_ISOSURFACE
#undef PEEL_ISO_COUNTS
#undef PEEL_ISO_OPACITY
#endif
#ifdef PEEL_SLICE
#undef PEEL_SLICE_BEYOND
#undef PEEL_SLICE_OPACITY
#endif
#ifdef PEEL_BINARY_MASK
#undef PEEL_MASK_VALUE
#endif
#ifdef PEEL_TRANSFER_2D
#undef PEEL_PRECOMPUTE_GRADIENT
#endif
#ifdef PEEL_INDEPENDENT
#undef PEEL_COMPONENTS_BEGIN
#undef PEEL_COMPONENT_OPACITY
#endif
  }
#ifdef PEEL_DEBUG_SAMPLES
  g_fragColor = peelDebugColor(); // test only: see vtkPeelSampling.glsl
#endif
