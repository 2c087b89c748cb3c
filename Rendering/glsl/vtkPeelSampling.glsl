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

// f(p): the volume, empty outside it (clamp-to-edge would smear its border
// over the enlarged box).
vec4 peelFetchVolume(vec3 texPos)
{
  if (peelOutsideVolume(texPos))
  {
    return vec4(in_peelEmptyRaw);
  }
  return texture3D(in_volume[0], texPos);
}

// Region 3: is flap material visible, i.e. does the transfer function that
// draws it give it opacity?
bool peelFlapVisible(vec4 raw)
{
  vec4 s = vec4(raw.r * in_volume_scale[0].r + in_volume_bias[0].r);
#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
  return texture2D(in_peelTransferFunction, vec2(s.w, 0.0)).a > 0.0;
#else
  return computeOpacity(s) > 0.0;
#endif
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

// f'(p) and where it came from (0 direct, 1 displaced, 2 empty). With
// mainSample, also records for the gradient whether its neighbours can skip
// the template (see g_peelFast). Written with one fetch site for the direct
// value and one for the displaced value: rasterisers that run every branch
// under a mask (llvmpipe) pay for each site.
vec4 peelSample(vec3 texPos, out int source, bool mainSample)
{
  vec3 u = (in_peelTexToTemplate * vec4(texPos, 1.0)).xyz;
  float outsideBox = peelMaxAbs(u) - 1.0;
  int region = 0;
  vec3 sourcePos = texPos;
  if (outsideBox <= 0.0)
  {
#ifdef PEEL_ANALYTIC
    // The rigid peel's exact inverse, no texture: s = R^-1 u, and the
    // regions of DESIGN.md section 3.2 decided at the sample itself.
    vec3 s = in_peelInverseRotation * u;
    region = peelRegion(u, s);
    if (region == 1 || region == 3)
    {
      sourcePos = (in_peelTemplateToTex * vec4(s, 1.0)).xyz;
    }
#else
    // Point-centred template grid: D interpolated trilinearly.
    vec3 n = vec3(textureSize(in_peelTemplate, 0));
    vec3 g = (u + 1.0) * 0.5 * (n - 1.0);
#ifdef PEEL_SMOOTH_REGIONS
    // Regions from the interpolated source position: the region tests of
    // DESIGN.md section 3.2 on (u, u + D), so region boundaries fall between
    // texels and cut surfaces have no staircase.
    vec3 d = texture3D(in_peelTemplate, (g + 0.5) / n).xyz;
    vec3 s = u + d;
    region = peelRegion(u, s);
    if (region == 1 || region == 3)
    {
      sourcePos = (in_peelTemplateToTex * vec4(s, 1.0)).xyz;
    }
#else
    // The thesis's binary mask: the region of the nearest grid point
    // (categories are never blended).
    region = int(texelFetch(in_peelTemplate, ivec3(floor(g + 0.5)), 0).a + 0.5);
    if (region == 1 || region == 3)
    {
      vec3 d = texture3D(in_peelTemplate, (g + 0.5) / n).xyz;
      sourcePos = (in_peelTemplateToTex * vec4(u + d, 1.0)).xyz;
    }
#endif
#endif
  }
  if (mainSample)
  {
    g_peelFast = outsideBox > 0.0
      ? outsideBox > in_peelGradientReach
      : peelBoundaryDistance(u, in_peelInverseRotation * u) > in_peelGradientReach;
    g_peelFastRegion = region;
    g_peelSourcePos = sourcePos;
  }
  bool displacedValid = !peelOutsideVolume(sourcePos);
  vec4 displaced = displacedValid ? texture3D(in_volume[0], sourcePos) : vec4(in_peelEmptyRaw);
  // Region 3: the flap only where it is visible, else what lies below.
  bool useDisplaced =
    region == 1 || (region == 3 && displacedValid && peelFlapVisible(displaced));
  if (region == 2)
  {
    source = 2;
    return vec4(in_peelEmptyRaw);
  }
  if (useDisplaced)
  {
    source = displacedValid ? 1 : 2;
    return displaced;
  }
  bool outside = peelOutsideVolume(texPos);
  source = outside ? 2 : 0;
  // Regions 0 and 3-underneath: the direct value (sourcePos == texPos when
  // the region is 0, so the fetch above already holds it).
  return (region == 0) ? displaced : peelFetchVolume(texPos);
}

// The main sample. Away from the template box it is the stock fetch (empty
// outside the volume), decided from the ray intervals with two compares.
// Near the box, one loop evaluates the main sample and, where lighting will
// need them (an opaque sample near a region boundary), the gradient's six
// neighbours by the full rule. One loop with one call site: rasterisers that
// run both sides of every branch under a mask (llvmpipe) then pay for one
// template evaluation per sample, and for seven only where a neighbour needs
// them.
vec4 peelSampleVolume(vec3 texPos)
{
  g_peelNear = g_currentT >= g_peelNearSpan.x && g_currentT <= g_peelNearSpan.y;
  vec4 result = vec4(in_peelEmptyRaw);
  int evaluations = g_peelNear ? 1 : 0;
  for (int k = 0; k < evaluations; ++k)
  {
    int axis = (k + 2) - 3 * ((k + 2) / 3); // k = 1, 2, 3 -> x, y, z; 4, 5, 6 -> x, y, z
    vec3 offset = vec3(0.0);
    offset[axis] = k == 0 ? 0.0 : (k <= 3 ? in_cellStep[0][axis] : -in_cellStep[0][axis]);
    int source;
    vec4 value = peelSample(texPos + offset, source, k == 0);
    if (k == 0)
    {
      result = value;
      g_peelSource = source;
#ifdef PEEL_SHADE
      // Only samples that can be opaque are lit: in_peelVisibleRange bounds
      // the scalars any transfer function in use gives opacity (cheaper
      // than a lookup).
      float scaled = value.r * in_volume_scale[0].r + in_volume_bias[0].r;
      if (!g_peelFast && source != 2 && scaled >= in_peelVisibleRange.x &&
        scaled <= in_peelVisibleRange.y)
      {
        evaluations = 7;
      }
#endif
    }
    else if (k <= 3)
    {
      g_peelForward[axis] = value.r;
    }
    else
    {
      g_peelBackward[axis] = value.r;
    }
  }
  if (g_peelNear)
  {
    return result;
  }
  if (g_currentT < g_peelVolumeSpan.x || g_currentT > g_peelVolumeSpan.y)
  {
    g_peelSource = 2;
    return vec4(in_peelEmptyRaw);
  }
  g_peelSource = 0;
  return texture3D(in_volume[0], texPos);
}

// Replaces computeLighting's computeGradient(g_dataPos, ...). Away from the
// template it is the stock gradient. Inside one region away from its
// boundaries it needs no template lookups: untouched material has the stock
// gradient; the flap is f(S(p)) with the rigid source map S, whose gradient
// is J^T grad f(S(p)) (J = dS/dp, constant for a rigid peel): the stock
// gradient at the source, transformed. Near boundaries (cut surfaces, the
// box's faces) the central differences of the full rule, evaluated with the
// main sample, so cut surfaces are shaded by their own normals.
vec4 peelComputeGradient(in vec3 texPos, in int c, in sampler3D volume, in int index)
{
  if (g_peelNear && !g_peelFast)
  {
    // As computeGradient: scale and bias, then differences over the spacing.
    vec3 g1 = g_peelForward * in_volume_scale[index][c] + in_volume_bias[index][c];
    vec3 g2 = g_peelBackward * in_volume_scale[index][c] + in_volume_bias[index][c];
    return vec4((g1 - g2) / in_cellSpacing[index], -1.0);
  }
  bool transformed = g_peelNear &&
    (g_peelFastRegion == 1 || (g_peelFastRegion == 3 && g_peelSource == 1));
  vec4 gradient = computeGradient(transformed ? g_peelSourcePos : texPos, c, volume, index);
  return transformed ? vec4(in_peelGradientTransform * gradient.xyz, gradient.w) : gradient;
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
