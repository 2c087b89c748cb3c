//PeelAway fills: inserted after the ray caster's last declaration tag
// (raw template), after all declarations. The template-aware sampling
// function f'(p) of docs/DESIGN.md §3.3, in the volume's texture coordinates. It
// replaces the main loop's volume fetch at g_dataPos, and computeLighting's call of
// computeGradient() by one whose central differences see the peel too.
// PEEL_COUNT peels are applied one after the other, as
// vtkPeelMath::SamplePeeledStack applies them: stage k (the k-th peel
// added) applies to what stages 0..k-1 show, so the last peel is met first.
//
// The CPU twin of these rules is Filters/vtkPeelSamplingRules.h;
// TestPeelVolumeMapperSamples compares the two sample by sample (the
// PEEL_DEBUG_SAMPLES block below). GLSL <-> C++ (namespace vtkPeelMath):
//
//   peelMaxAbs(u) - 1.0 <= 0.0      <-> InBox(u)
//   peelRegion(k, u, s)             <-> Classify(u, s), PeelStage::ThesisRegions
//   peelLocate(k, texPos, u, pos)   <-> LocateStage(stage, p, u, smooth, feature, from)
//   template texture3D / texelFetch <-> FetchTemplate
//   peelFeatureDistance(texPos)     <-> the feature callback (vtkPeelImageInterpolator)
//   peelLocate's PEEL_FEATURE part  <-> FeatureAlignedRegion
//   moved / empty selects on region <-> SourceForRegion
//   g_peelSource, g_peelMainSource  <-> SampleSource (0 Direct, 1 Displaced, 2 Empty)
//   peelSampleVolume's descent      <-> detail::SampleStage (stage k, then k - 1 ...)
//   peelComputeOpacity's retry      <-> SampleStage's region-3 branch (visible)
//   peelStockSample, peelOutsideVolume <-> SampleStage at k < 0 (the volume callback)
//   peelMaskAt at the source (binary mask) <-> vtkPeelDeformWorker::MaskedVolume
//   PEEL_DEBUG_SAMPLES capture      <-> SampleTrace
//
// Where they differ by construction: this code is iterative, the C++
// recursive. GLSL has no recursion, and a fetch behind a branch slows the
// whole ray loop on SIMD rasterisers (see below), so each iteration of the
// ray loop makes one template evaluation and one volume fetch and the
// descent through the stages lives in globals (g_peelPos, g_peelStage,
// g_peelLayered, g_peelForced); SampleStage recurses. Both try the same
// things in the same order: the highest stage whose box holds the point, a
// region-3 flap before what lies below it, the deepest region-3 stage
// retried first. A region-3 flap shows where its composited opacity is not
// 0 here, where visible(value) says so there; outside the volume is decided
// from the ray's interval away from the boxes here, by the volume callback
// there; this code works in float and texture coordinates, the C++ in
// double and data space. The analytic mode and the gradient, stretch and
// boundary-distance functions (speed only) have no C++ twin, nor has the
// stock ray's first sample, read even past the box (peelIsFirstSample: the
// stock image at angle 0, which the CPU reference does not draw).

// in_peelTemplate (sampler3D; template mode only: the templates of all
// peels, stacked along z) and the per-stage arrays are custom uniforms of
// the volume's shader property, declared at VTK::CustomUniforms::Dec.
// PEEL_ANALYTIC selects the analytic mode: the rigid peel's exact inverse
// instead of the template texture; PEEL_SMOOTH_REGIONS decides the
// template's regions from the interpolated source position instead of the
// nearest grid point.

#ifdef PEEL_BINARY_MASK
// The mapper's binary mask at a position (the stock body's lookup, which
// the mapper's replacement sends here in the stock copy of the loop).
vec4 peelMaskAt(vec3 texPos)
{
  return texture3D(in_mask, texPos);
}
#endif

// Whether the ray is at the stock ray's first sample, which the stock ray
// caster takes wherever it lies (g_peelFirstT).
bool peelIsFirstSample()
{
  return abs(g_currentT - g_peelFirstT) < 0.5;
}

bool peelOutsideVolume(vec3 texPos)
{
  return any(lessThan(texPos, in_texMin[0])) || any(greaterThan(texPos, in_texMax[0]));
}

float peelMaxAbs(vec3 v)
{
  vec3 a = abs(v);
  return max(max(a.x, a.y), a.z);
}

// Signed distance (template units, max norm; negative inside) to the flap
// region F = { |u| <= 1, u.x > 0, u.z > 0 }: exact inside, a lower bound
// outside, so |peelFlapDistance| never overstates the distance to F's
// boundary.
float peelFlapDistance(vec3 u)
{
  return max(max(-u.x, -u.z), peelMaxAbs(u) - 1.0);
}

// Distance from u to the nearest place where the region can change: the
// boundary of F for u itself and for its exact source s = R^-1 u (the
// regions are decided by "u in F" and "s in F").
float peelBoundaryDistance(vec3 u, vec3 s)
{
  return min(abs(peelFlapDistance(u)), abs(peelFlapDistance(s)));
}

#ifdef PEEL_DEBUG_SAMPLES
// Test only (TestPeelVolumeMapperSamples defines PEEL_DEBUG_SAMPLES and the
// custom uniforms in_debugSampleIndex and in_debugSampleQuantity on the
// volume's shader property): the ray's colour becomes one quantity of one
// template-aware sample, the in_debugSampleIndex-th (0: the first) whose
// point lies in a template box, as exact bytes (alpha 1): quantity 0: 1 +
// its region at the highest stage whose box holds it, 1 + its source (0
// direct, 1 displaced, 2 empty), 1 + that stage ((255, 255, 255): no such
// sample); 1 to 3: its point's texture coordinates x, y, z; 4 to 6: where
// its descent ended (the point read, or found empty), x, y, z; coordinates
// as (t + 1) / 3, 24-bit fixed point in RGB (t in [-1, 2]). The C++ twin is
// vtkPeelMath::SampleTrace.
int g_peelDebugState = 0; // 0 looking, 1 capturing, 2 done
int g_peelDebugSeen = 0;  // samples in a box passed so far
ivec3 g_peelDebugCodes = ivec3(254);
vec3 g_peelDebugPoint = vec3(0.0);
vec3 g_peelDebugEnd = vec3(0.0);

vec3 peelDebugFixed(float t)
{
  float n = floor(clamp((t + 1.0) / 3.0, 0.0, 1.0) * 16777215.0 + 0.5);
  float r = floor(n * (1.0 / 65536.0));
  n -= r * 65536.0;
  float g = floor(n * (1.0 / 256.0));
  return vec3(r, g, n - g * 256.0) / 255.0;
}

// The ray's colour once the loop is done (vtkPeelRayLoop.glsl).
vec4 peelDebugColor()
{
  int q = in_debugSampleQuantity;
  vec3 rgb = g_peelDebugState == 0 ? vec3(1.0) : vec3(g_peelDebugCodes) / 255.0;
  vec3 at = q <= 3 ? g_peelDebugPoint : g_peelDebugEnd;
  int axis = q <= 3 ? q - 1 : q - 4;
  rgb = (q == 0 || g_peelDebugState == 0) ? rgb : peelDebugFixed(at[axis]);
  return vec4(rgb, 1.0);
}

// Called at the end of every evaluation: the sample's first evaluation
// gives its point, stage and region; its last main evaluation (phase 0, the
// last step of its descent or retry) its source and end point.
void peelDebugCapture(bool first, bool mainSample, vec3 texPos, int k, int region, int source,
  vec3 end)
{
  g_peelDebugState = (first && g_peelDebugState == 1) ? 2 : g_peelDebugState;
  if (first && g_peelDebugState == 0 && k >= 0)
  {
    if (g_peelDebugSeen == in_debugSampleIndex)
    {
      g_peelDebugState = 1;
      g_peelDebugPoint = texPos;
      g_peelDebugCodes = ivec3(1 + region, 0, 1 + k);
    }
    ++g_peelDebugSeen;
  }
  if (mainSample && g_peelDebugState == 1)
  {
    g_peelDebugCodes.y = 1 + source;
    g_peelDebugEnd = end;
  }
}
#endif

#if defined(PEEL_ANALYTIC) || defined(PEEL_SMOOTH_REGIONS)
// The region of docs/DESIGN.md §3.2 for a point u in the box of stage k
// and its source s, as vtkPeelMath::Classify (region 3 reads as 1 with the
// thesis's regions).
int peelRegion(int k, vec3 u, vec3 s)
{
  bool targetInFlap = u.x > 0.0 && u.z > 0.0;
  bool sourceInFlap = s.x > 0.0 && s.z > 0.0 && peelMaxAbs(s) <= 1.0;
  return sourceInFlap ? ((targetInFlap || in_peelThesisRegions[k] > 0.5) ? 1 : 3)
                      : (targetInFlap ? 2 : 0);
}
#endif

// How the shader is written for speed. Rasterisers that run SIMD lanes
// under masks (llvmpipe) execute the code behind a branch whether or not a
// lane takes it, and a texture fetch behind a branch or inside an inner
// loop slows the whole ray loop down even where it never runs
// (docs/PERFORMANCE.md, "What llvmpipe charges for"). So the
// ray loop holds one template evaluation and one volume fetch, in
// straight-line code with positions chosen by selects; the loops over the
// stages hold only arithmetic. Samples that need more evaluations (a point
// inside the boxes of several peels, the gradient's six neighbours near a
// region boundary, the region-3 value below an invisible flap) take further
// iterations of the ray loop itself, which then does not advance: each lane
// of a group runs its own sequence, and only lanes that need them pay for
// the extra steps. (Loops inside the ray loop do not help there: their body
// costs once per iteration even where no lane enters it.) The ray loop that
// holds this function runs only through the stretches near the template
// boxes; elsewhere a copy of the stock loop samples (vtkPeelRayLoop.glsl).

#ifdef PEEL_FEATURE
// The feature of interest (PEEL_FEATURE: Feature alignment only):
// in_peelFeature (sampler3D, R8, linear) holds vtkPeelFeatureField's signed
// max-norm distance to the feature's surface in voxels, negative inside,
// encoded as v / 16 - 8; in_peelTexToFeature maps the volume's texture
// coordinates to its own. Interpolated, its zero level falls between voxels.
float peelFeatureDistance(vec3 texPos)
{
  vec3 m = (in_peelTexToFeature * vec4(texPos, 1.0)).xyz;
  return texture3D(in_peelFeature, m).r * (255.0 / 16.0) - 8.0;
}

// By how much the last peelLocate's point (and its source, if displaced)
// clear the feature's surface beyond the gradient's reach
// (in_peelFeatureReach: at the point, at the source): where positive, every
// neighbour of the gradient lies on the same side of it.
float g_peelFeatureSlack = 0.0;
#endif

// The region at stage k of point texPos inside its box (u: texPos in the
// stage's template space): 0 untouched, 1 displaced, 2 empty, 3 flap or
// what lies below (docs/DESIGN.md §3.2); displacedPos is where a
// displaced value comes from.
int peelLocate(int k, vec3 texPos, vec3 u, out vec3 displacedPos)
{
#ifdef PEEL_ANALYTIC
  // The rigid peel's exact inverse, no texture: s = R^-1 u, and the
  // regions decided at the sample itself.
  vec3 s = mat3(in_peelInverseRotation[k]) * u;
  int region = peelRegion(k, u, s);
#else
  // Point-centred template grid of in_peelTemplatePoints[k] points, its
  // first texel at in_peelTemplateOrigin[k]: D interpolated trilinearly.
#if PEEL_COUNT == 1
  vec3 n = vec3(textureSize(in_peelTemplate, 0));
  vec3 g = (u + 1.0) * 0.5 * (n - 1.0);
  vec3 s = u + texture3D(in_peelTemplate, (g + 0.5) / n).xyz;
#else
  vec3 n = in_peelTemplatePoints[k];
  vec3 g = (u + 1.0) * 0.5 * (n - 1.0);
  vec3 size = vec3(textureSize(in_peelTemplate, 0));
  vec3 s = u + texture3D(in_peelTemplate, (g + in_peelTemplateOrigin[k] + 0.5) / size).xyz;
#endif
#ifdef PEEL_SMOOTH_REGIONS
  // Regions from the interpolated source position: the region tests on
  // (u, u + D), so region boundaries fall between texels and cut surfaces
  // have no staircase.
  int region = peelRegion(k, u, s);
#else
  // The thesis's binary mask: the region of the nearest grid point
  // (categories are never blended).
  ivec3 nearest = ivec3(floor(g + 0.5) + in_peelTemplateOrigin[k]);
  int region = int(texelFetch(in_peelTemplate, nearest, 0).a + 0.5);
#endif
#endif
  displacedPos = (in_peelTemplateToTex[k] * vec4(s, 1.0)).xyz;
#ifdef PEEL_FEATURE
  // Aligned with the feature (thesis Eq. 3.5, vtkPeelMath::
  // FeatureAlignedRegion): the feature is never displaced; displaced
  // material whose source lies in it is empty, and over untouched material
  // (region 3) what lies below shows.
  float here = peelFeatureDistance(texPos);
  float there = peelFeatureDistance(displacedPos);
  bool moved = region == 1 || region == 3;
  g_peelFeatureSlack = min(abs(here) - in_peelFeatureReach[k].x,
    moved ? abs(there) - in_peelFeatureReach[k].y : 1.0);
  region = here < 0.0 ? 0 : ((moved && there < 0.0) ? (region == 3 ? 0 : 2) : region);
#endif
  return region;
}

// One evaluation of the sampling function per iteration of the ray loop
// (replaces the ray caster's volume fetch; peelComputeOpacity, called next
// with its opacity, decides what follows). Phase 0 evaluates the sample at
// texPos. Where lighting needs the full rule's central differences (an
// opaque sample near a region boundary), phases 1 to 6 evaluate its
// neighbours +x, +y, +z, -x, -y, -z in the next six iterations and phase 7
// composites the sample. A point descends through the peels from the last
// one: each iteration applies the highest stage whose box holds it, and a
// point that a lower stage's box still holds goes on in the next iteration.
// A region-3 stage whose flap value shows nothing is taken as region 0
// (what lies below) and the point evaluated again. Until the sample is
// complete, nothing is composited and g_peelAdvance = 0 holds the ray where
// it is. Away from the template boxes the evaluation is the stock fetch at
// texPos (empty outside the volume, decided from the ray's interval as the
// stock ray's end is).
vec4 peelSampleVolume(vec3 texPos)
{
  int phase = g_peelPhase;
  bool mainSample = phase == 0;
  bool neighbourSample = phase >= 1 && phase <= 6;
  int axis = (phase + 2) - 3 * ((phase + 2) / 3); // 1, 2, 3 -> x, y, z; 4, 5, 6 -> x, y, z
  vec3 offset = vec3(0.0);
  offset[axis] = neighbourSample ? (phase <= 3 ? in_cellStep[0][axis] : -in_cellStep[0][axis]) : 0.0;

  // Where this iteration's descent starts: the point itself, or where the
  // last iteration left it (one peel: always the point).
#if PEEL_COUNT > 1
  bool fresh = !g_peelContinue;
  vec3 p = fresh ? texPos + offset : g_peelPos;
  int top = fresh ? PEEL_COUNT - 1 : g_peelStage;
#else
  const bool fresh = true;
  vec3 p = texPos + offset;
  const int top = 0;
#endif

  // The highest stage at or below top whose box holds p (arithmetic only);
  // whether the stages passed above it are clear of p by the gradient's
  // reach, and whether p is near any box.
#if PEEL_COUNT == 1
  vec3 u = (in_peelTexToTemplate[0] * vec4(p, 1.0)).xyz;
  float outsideBox0 = peelMaxAbs(u) - 1.0;
  int k = outsideBox0 <= 0.0 ? 0 : -1;
  bool clearAbove = outsideBox0 <= 0.0 || outsideBox0 > in_peelGradientReach[0];
  bool nearAny = outsideBox0 <= in_peelGradientReach[0];
#else
  int k = -1;
  vec3 u = vec3(0.0);
  bool clearAbove = true;
  bool nearAny = false;
  for (int i = PEEL_COUNT - 1; i >= 0; --i)
  {
    vec3 ui = (in_peelTexToTemplate[i] * vec4(p, 1.0)).xyz;
    float outsideBox = peelMaxAbs(ui) - 1.0;
    bool considered = i <= top && k < 0;
    bool inside = considered && outsideBox <= 0.0;
    clearAbove = clearAbove && (!considered || inside || outsideBox > in_peelGradientReach[i]);
    nearAny = nearAny || (considered && outsideBox <= in_peelGradientReach[i]);
    k = inside ? i : k;
    u = inside ? ui : u;
  }
#endif

  // The evaluation of that stage: region and source from its template, then
  // one fetch.
  int stage = PEEL_COUNT == 1 ? 0 : max(k, 0);
  vec3 displacedPos;
  int region = peelLocate(stage, p, u, displacedPos);
  region = k >= 0 ? region : 0;
  bool forced = ((g_peelForced >> stage) & 1) != 0;
  region = (forced && region == 3) ? 0 : region;
  bool moved = region == 1 || region == 3;
  vec3 next = moved ? displacedPos : p;
#if PEEL_COUNT > 1
  int layered = (fresh ? 0 : g_peelLayered) | (region == 3 ? (1 << stage) : 0);
  bool displaced = (fresh ? false : g_peelDisplaced) || moved;
  int movedStages = (fresh ? 0 : g_peelMoved) | (moved ? (1 << stage) : 0);
#else
  int layered = region == 3 ? 1 : 0;
  bool displaced = moved;
  int movedStages = moved ? 1 : 0;
#endif

  // Whether the box of a lower stage holds the next position: the descent
  // then goes on in the next iteration (arithmetic only).
  bool more = false;
  bool clearBelow = true;
#if PEEL_COUNT > 1
  for (int i = PEEL_COUNT - 2; i >= 0; --i)
  {
    vec3 ui = (in_peelTexToTemplate[i] * vec4(next, 1.0)).xyz;
    float outsideBox = peelMaxAbs(ui) - 1.0;
    bool considered = i < k;
    more = more || (considered && outsideBox <= 0.0);
    clearBelow = clearBelow && (!considered || outsideBox > in_peelGradientReach[i]);
  }
#endif
  more = more && region != 2 && phase != 7;

  bool near = (mainSample && g_peelNewPoint) ? nearAny : g_peelNear;
  bool outside = near ? peelOutsideVolume(next)
                      : g_currentT < g_peelVolumeSpan.x || g_currentT > g_peelVolumeSpan.y;
  // The stock ray's first sample is read even past the box (undisplaced).
  outside = outside && !(mainSample && !displaced && peelIsFirstSample());
#ifdef PEEL_SLICE
  // The slice's sample lies on the plane, not on the ray's lattice.
  outside = peelOutsideVolume(next);
#endif
  vec4 value = texture3D(in_volume[0], next);
  bool empty = outside || region == 2;
#ifdef PEEL_BINARY_MASK
  // The mapper's binary mask, read where the sample's value comes from
  // (nearest texel, as the stock body reads it): masked material is empty,
  // as the stock ray caster skips it. Only the sample itself: the stock
  // gradient's neighbours ignore the mask.
  empty = empty || (mainSample && peelMaskAt(next).r <= 0.0);
#endif
  int source = empty ? 2 : (displaced ? 1 : 0);
  value = empty ? in_peelEmptyRaw : value;

  if (mainSample)
  {
    // Whether every neighbour of the gradient meets each stage in this
    // sample's region, away from the boxes' faces and the flaps'
    // boundaries.
    bool clear = k < 0 ||
      peelBoundaryDistance(u, mat3(in_peelInverseRotation[stage]) * u) > in_peelGradientReach[stage];
#ifdef PEEL_FEATURE
    clear = clear && (k < 0 || g_peelFeatureSlack > 0.0);
#endif
#ifdef PEEL_CURL
    // A curling peel's source map is not linear: its gradients are always
    // the full rule's differences (in_peelRigid: 1 rigid, 0 curling).
    clear = clear && (k < 0 || in_peelRigid[stage] > 0.5);
#endif
    clear = clear && clearAbove && (more || region == 2 || clearBelow);
    g_peelFast = (g_peelNewPoint || g_peelFast) && (!near || clear);
    g_peelNear = near;
    g_peelSourcePos = next;
    g_peelMainMoved = movedStages;
    g_peelMainValue = value;
    g_peelMainSource = source;
  }
#if PEEL_COUNT > 1
  g_peelContinue = more;
#endif
  g_peelLayered = layered;
#if PEEL_COUNT > 1
  g_peelPos = next;
  g_peelStage = k - 1;
  g_peelDisplaced = displaced;
  g_peelMoved = movedStages;
#endif
#ifdef PEEL_DEBUG_SAMPLES
  peelDebugCapture(mainSample && fresh && g_peelNewPoint, mainSample, texPos, k, region, source, next);
#endif
  g_peelValue = PEEL_STORED_VALUE(value);
  g_peelSource = phase == 7 ? g_peelMainSource : source;
  return phase == 7 ? g_peelMainValue : value;
}

// The stock body's sampling between the stretches (vtkPeelRayLoop.glsl):
// the stock fetch, empty outside the volume (decided from the ray's
// interval, as the stock ray's end is).
vec4 peelStockSample(vec3 texPos)
{
  bool outside = (g_currentT < g_peelVolumeSpan.x || g_currentT > g_peelVolumeSpan.y) &&
    !peelIsFirstSample();
  vec4 value = texture3D(in_volume[0], texPos);
  g_peelSource = outside ? 2 : 0;
  return outside ? in_peelEmptyRaw : value;
}

// The opacity that decides whether a value can be seen. With independent
// components (PEEL_INDEPENDENT) the ray caster composites each component
// with a weight above 0 by its own transfer function: a value shows where
// one of those gives it opacity (their largest opacity). Otherwise the
// ray caster's one lookup (dependent components: the opacity of their
// last component).
float peelValueOpacity(vec4 scalar)
{
#ifdef PEEL_INDEPENDENT
  float opacity = 0.0;
  for (int i = 0; i < PEEL_COMPONENTS; ++i)
  {
    opacity = max(opacity, in_componentWeight[i] > 0.0 ? computeOpacity(scalar, i) : 0.0);
  }
  return opacity;
#else
  return computeOpacity(scalar);
#endif
}

float peelStockOpacity(vec4 scalar)
{
  return g_peelSource == 2 ? 0.0 : peelValueOpacity(scalar);
}

#ifdef PEEL_INDEPENDENT
// One component's opacity in the stock copy of the loop (composite
// blending with independent components): 0 where the sample is empty.
float peelStockComponentOpacity(vec4 scalar, int i)
{
  return g_peelSource == 2 ? 0.0 : computeOpacity(scalar, i);
}
#endif

// The next stretch of template-aware samples that ends at or after step t:
// the peels' stretches that overlap it merged into one ((3e38, -3e38):
// none is left).
vec2 peelNextStretch(float t)
{
#if PEEL_COUNT == 1
  vec2 span = g_peelSpans[0];
  return span.y >= t ? span : vec2(3.0e38, -3.0e38);
#else
  float start = 3.0e38;
  for (int i = 0; i < PEEL_COUNT; ++i)
  {
    vec2 span = g_peelSpans[i];
    start = span.y >= t ? min(start, span.x) : start;
  }
  float end = -3.0e38;
  for (int pass = 0; pass < PEEL_COUNT; ++pass)
  {
    for (int i = 0; i < PEEL_COUNT; ++i)
    {
      vec2 span = g_peelSpans[i];
      bool joins = span.y >= t && span.x <= max(end, start) + 1.0;
      end = joins ? max(end, span.y) : end;
    }
  }
  return start <= end ? vec2(start, end) : vec2(3.0e38, -3.0e38);
#endif
}

// Replaces computeLighting's computeGradient(g_dataPos, ...), which both
// lighting and gradient opacity use. Away from the
// templates it is the stock gradient. Inside one region of every peel away
// from its boundaries it needs no template lookups: untouched material has
// the stock gradient; displaced material is f(S(p)) with S the composition
// of the rigid source maps of the peels that displaced it, whose gradient is
// J^T grad f(S(p)) (J = dS/dp, constant for rigid peels): the stock gradient
// at the source, transformed. Near boundaries (cut surfaces, the boxes'
// faces) the central differences of the full rule, evaluated with the main
// sample, so cut surfaces are shaded by their own normals and get their own
// gradient opacity. Both are computed and one selected (no fetch behind a
// branch). With gradient opacity the result is computeGradient's: the unit
// direction and the magnitude in [0, 1]; a rigid map keeps the magnitude,
// so the transformed gradient keeps its .w and is normalised again.
vec4 peelComputeGradient(in vec3 texPos, in int c, in sampler3D volume, in int index)
{
  bool transformed = g_peelNear && g_peelMainSource == 1;
  vec4 gradient = computeGradient(transformed ? g_peelSourcePos : texPos, c, volume, index);
  // Through the peels that moved the sample, the first applied (the
  // innermost map) first: J^T of the composition is J_last^T ... J_first^T.
#if PEEL_COUNT == 1
  gradient.xyz = transformed ? mat3(in_peelGradientTransform[0]) * gradient.xyz : gradient.xyz;
#else
  for (int i = 0; i < PEEL_COUNT; ++i)
  {
    bool moved = transformed && ((g_peelMainMoved >> i) & 1) != 0;
    gradient.xyz = moved ? mat3(in_peelGradientTransform[i]) * gradient.xyz : gradient.xyz;
  }
#endif
  // As computeGradient: scale and bias, then differences over the spacing.
  vec3 g1 = peelNeighbours(g_peelForward, c) * in_volume_scale[index][c] + in_volume_bias[index][c];
  vec3 g2 = peelNeighbours(g_peelBackward, c) * in_volume_scale[index][c] + in_volume_bias[index][c];
#ifdef PEEL_GRADIENT_OPACITY
  float len = length(gradient.xyz);
  gradient.xyz = (transformed && len > 0.0) ? gradient.xyz / len : gradient.xyz;
  // computeGradient's magnitude rule, step for step: differences in data
  // values, over the spacing relative to its mean, the magnitude relative
  // to a quarter of the scalar range.
  float range = in_scalarsRange[4 * index + c][1] - in_scalarsRange[4 * index + c][0];
  g1 = in_scalarsRange[4 * index + c][0] + range * g1;
  g2 = in_scalarsRange[4 * index + c][0] + range * g2;
  g2 = g1 - g2;
  float avgSpacing = (in_cellSpacing[index].x + in_cellSpacing[index].y + in_cellSpacing[index].z) / 3.0;
  g2 /= in_cellSpacing[index] * 2.0 / avgSpacing;
  float magnitude = length(g2);
  g2 = magnitude > 0.0 ? normalize(g2) : vec3(0.0);
  range = range != 0.0 ? range : 1.0;
  vec4 full = vec4(g2, clamp(magnitude / (0.25 * range), 0.0, 1.0));
#else
  vec4 full = vec4((g1 - g2) / in_cellSpacing[index], -1.0);
#endif
  return (g_peelNear && !g_peelFast) ? full : gradient;
}

// Entry and exit (in steps of dir from origin) of the box [lo, hi]; empty
// when x > y.
vec2 peelRayBox(vec3 origin, vec3 dir, vec3 lo, vec3 hi)
{
  vec3 inv = 1.0 / dir;
  vec3 t0 = (lo - origin) * inv;
  vec3 t1 = (hi - origin) * inv;
  vec3 tmin = min(t0, t1);
  vec3 tmax = max(t0, t1);
  return vec2(max(max(tmin.x, tmin.y), tmin.z), min(min(tmax.x, tmax.y), tmax.z));
}
