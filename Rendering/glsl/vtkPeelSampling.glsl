//PeelAway fills: inserted before the ray caster's "uniform float in_scale;"
// (raw template), after all declarations. The template-aware sampling
// function f'(p) of DESIGN.md §3.3, in the volume's texture coordinates. It
// replaces texture3D(in_volume[0], g_dataPos), and computeLighting's call of
// computeGradient() by one whose central differences see the peel too.

// in_peelTemplate (sampler3D; template mode only) and the matrices are
// custom uniforms of the volume's shader property, declared at
// VTK::CustomUniforms::Dec. PEEL_ANALYTIC selects the analytic mode: the
// rigid peel's exact inverse instead of the template texture;
// PEEL_SMOOTH_REGIONS decides the template's regions from the interpolated
// source position instead of the nearest grid point.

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

#if defined(PEEL_ANALYTIC) || defined(PEEL_SMOOTH_REGIONS)
// The region of DESIGN.md section 3.2 for a point u in the box and its
// source s, as vtkPeelMath::Classify (region 3 reads as 1 with the thesis's
// regions).
int peelRegion(vec3 u, vec3 s)
{
  bool targetInFlap = u.x > 0.0 && u.z > 0.0;
  bool sourceInFlap = s.x > 0.0 && s.z > 0.0 && peelMaxAbs(s) <= 1.0;
  return sourceInFlap ? ((targetInFlap || in_peelThesisRegions > 0.5) ? 1 : 3)
                      : (targetInFlap ? 2 : 0);
}
#endif

// How the shader is written for speed. Rasterisers that run SIMD lanes
// under masks (llvmpipe) execute the code behind a branch whether or not a
// lane takes it, and (measured) a texture fetch behind a branch or inside an
// inner loop slows the whole ray loop down even where it never runs. So the
// ray loop holds one template evaluation and one volume fetch, in
// straight-line code with positions chosen by selects. Samples that need
// more evaluations (the gradient's six neighbours near a region boundary,
// the region-3 value below an invisible flap) take further iterations of the
// ray loop itself, which then does not advance: each lane of a group runs
// its own sequence, and only lanes that need them pay for the extra steps.
// (Loops inside the ray loop do not help there: their body costs once per
// iteration even where no lane enters it.)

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

// The region of point texPos (0 untouched, 1 displaced, 2 empty, 3 flap or
// what lies below, DESIGN.md section 3.2) and the position its value comes
// from (texPos itself in regions 0 and 2). u is texPos in template space.
int peelLocate(vec3 texPos, vec3 u, out vec3 sourcePos)
{
  bool inBox = peelMaxAbs(u) <= 1.0;
#ifdef PEEL_ANALYTIC
  // The rigid peel's exact inverse, no texture: s = R^-1 u, and the
  // regions decided at the sample itself.
  vec3 s = in_peelInverseRotation * u;
  int region = peelRegion(u, s);
#else
  // Point-centred template grid: D interpolated trilinearly.
  vec3 n = vec3(textureSize(in_peelTemplate, 0));
  vec3 g = (u + 1.0) * 0.5 * (n - 1.0);
  vec3 s = u + texture3D(in_peelTemplate, (g + 0.5) / n).xyz;
#ifdef PEEL_SMOOTH_REGIONS
  // Regions from the interpolated source position: the region tests on
  // (u, u + D), so region boundaries fall between texels and cut surfaces
  // have no staircase.
  int region = peelRegion(u, s);
#else
  // The thesis's binary mask: the region of the nearest grid point
  // (categories are never blended).
  int region = int(texelFetch(in_peelTemplate, ivec3(floor(g + 0.5)), 0).a + 0.5);
#endif
#endif
  region = inBox ? region : 0;
  vec3 displacedPos = (in_peelTemplateToTex * vec4(s, 1.0)).xyz;
#ifdef PEEL_FEATURE
  // Aligned with the feature (thesis Eq. 3.5, vtkPeelMath::
  // FeatureAlignedRegion): the feature is never displaced; displaced
  // material whose source lies in it is empty, and over untouched material
  // (region 3) what lies below shows.
  float here = peelFeatureDistance(texPos);
  float there = peelFeatureDistance(displacedPos);
  bool moved = region == 1 || region == 3;
  g_peelFeatureSlack = min(abs(here) - in_peelFeatureReach.x,
    moved ? abs(there) - in_peelFeatureReach.y : 1.0);
  region = here < 0.0 ? 0 : ((moved && there < 0.0) ? (region == 3 ? 0 : 2) : region);
#endif
  bool displaced = region == 1 || region == 3;
  sourcePos = displaced ? displacedPos : texPos;
  return region;
}

// One evaluation of the sampling function per iteration of the ray loop
// (replaces the ray caster's volume fetch; peelComputeOpacity, called next
// with its opacity, decides what follows). Phase 0 evaluates the sample at
// texPos. Where lighting needs the full rule's central differences (an
// opaque sample near a region boundary), phases 1 to 6 evaluate its
// neighbours +x, +y, +z, -x, -y, -z in the next six iterations and phase 7
// composites the sample. A region-3 point whose flap value is invisible is
// evaluated again, as region 0 (what lies below), in the next iteration.
// Until the sample is complete, nothing is composited and g_peelAdvance = 0
// holds the ray where it is. Away from the template box the evaluation is
// the stock fetch at texPos (empty outside the volume, decided from the
// ray's interval as the stock ray's end is).
vec4 peelSampleVolume(vec3 texPos)
{
  int phase = g_peelPhase;
  bool mainSample = phase == 0;
  bool neighbourSample = phase >= 1 && phase <= 6;
  int axis = (phase + 2) - 3 * ((phase + 2) / 3); // 1, 2, 3 -> x, y, z; 4, 5, 6 -> x, y, z
  vec3 offset = vec3(0.0);
  offset[axis] = neighbourSample ? (phase <= 3 ? in_cellStep[0][axis] : -in_cellStep[0][axis]) : 0.0;
  vec3 p = texPos + offset;

  // The evaluation: region and source from the template near its box, then
  // one fetch.
  bool near = mainSample
    ? g_currentT >= g_peelNearSpan.x && g_currentT <= g_peelNearSpan.y
    : g_peelNear;
  vec3 u = (in_peelTexToTemplate * vec4(p, 1.0)).xyz;
  vec3 sourcePos;
  int region = peelLocate(p, u, sourcePos);
  bool templated = near && !g_peelRetry;
  region = templated ? region : 0;
  sourcePos = templated ? sourcePos : p;
  bool outside = near ? peelOutsideVolume(sourcePos)
                      : g_currentT < g_peelVolumeSpan.x || g_currentT > g_peelVolumeSpan.y;
  vec4 value = texture3D(in_volume[0], sourcePos);
  bool empty = outside || region == 2;
  int source = empty ? 2 : (region == 0 ? 0 : 1);
  value = empty ? vec4(in_peelEmptyRaw) : value;

  if (mainSample)
  {
    // Whether every neighbour of the gradient lies in this sample's region,
    // away from the box's faces and the flap's boundaries.
    float outsideBox = peelMaxAbs(u) - 1.0;
    g_peelFast = !near ||
      (outsideBox > 0.0 ? outsideBox > in_peelGradientReach
                        : peelBoundaryDistance(u, in_peelInverseRotation * u) > in_peelGradientReach);
#ifdef PEEL_FEATURE
    g_peelFast = g_peelFast && (!near || g_peelFeatureSlack > 0.0);
#endif
    g_peelNear = near;
    g_peelFastRegion = region;
    g_peelSourcePos = sourcePos;
    g_peelMainValue = value;
    g_peelMainSource = source;
  }
  g_peelRegion = region;
  g_peelValue = value.r;
  g_peelSource = phase == 7 ? g_peelMainSource : source;
  return phase == 7 ? g_peelMainValue : value;
}

// Replaces computeLighting's computeGradient(g_dataPos, ...). Away from the
// template it is the stock gradient. Inside one region away from its
// boundaries it needs no template lookups: untouched material has the stock
// gradient; the flap is f(S(p)) with the rigid source map S, whose gradient
// is J^T grad f(S(p)) (J = dS/dp, constant for a rigid peel): the stock
// gradient at the source, transformed. Near boundaries (cut surfaces, the
// box's faces) the central differences of the full rule, evaluated with the
// main sample, so cut surfaces are shaded by their own normals. Both are
// computed and one selected (no fetch behind a branch).
vec4 peelComputeGradient(in vec3 texPos, in int c, in sampler3D volume, in int index)
{
  bool transformed = g_peelNear &&
    (g_peelFastRegion == 1 || (g_peelFastRegion == 3 && g_peelSource == 1));
  vec4 gradient = computeGradient(transformed ? g_peelSourcePos : texPos, c, volume, index);
  gradient.xyz = transformed ? in_peelGradientTransform * gradient.xyz : gradient.xyz;
  // As computeGradient: scale and bias, then differences over the spacing.
  vec3 g1 = g_peelForward * in_volume_scale[index][c] + in_volume_bias[index][c];
  vec3 g2 = g_peelBackward * in_volume_scale[index][c] + in_volume_bias[index][c];
  vec4 full = vec4((g1 - g2) / in_cellSpacing[index], -1.0);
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
