//PeelAway fills: inserted before the ray caster's "uniform float in_scale;"
// (raw template), after all declarations. The template-aware sampling
// function f'(p) of DESIGN.md §3.3, in the volume's texture coordinates. It
// replaces texture3D(in_volume[0], g_dataPos) and the six texture3D(volume, ...)
// fetches of computeGradient(), so gradients see the peel too.

// in_peelTemplate (sampler3D) and the matrices are custom uniforms of the
// volume's shader property, declared at VTK::CustomUniforms::Dec.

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

// f'(p) and where it came from (0 direct, 1 displaced, 2 empty).
vec4 peelSample(vec3 texPos, out int source)
{
  bool outside = peelOutsideVolume(texPos);
  source = outside ? 2 : 0;
  vec3 u = (in_peelTexToTemplate * vec4(texPos, 1.0)).xyz;
  if (any(greaterThan(abs(u), vec3(1.0))))
  {
    return peelFetchVolume(texPos);
  }
  // Point-centred template grid: D interpolated, the region from the nearest
  // point (categories are never blended).
  vec3 n = vec3(textureSize(in_peelTemplate, 0));
  vec3 g = (u + 1.0) * 0.5 * (n - 1.0);
  int region = int(texelFetch(in_peelTemplate, ivec3(floor(g + 0.5)), 0).a + 0.5);
  if (region == 0)
  {
    return peelFetchVolume(texPos);
  }
  if (region == 2)
  {
    source = 2;
    return vec4(in_peelEmptyRaw);
  }
  vec3 d = texture3D(in_peelTemplate, (g + 0.5) / n).xyz;
  vec3 sourcePos = (in_peelTemplateToTex * vec4(u + d, 1.0)).xyz;
  bool sourceOutside = peelOutsideVolume(sourcePos);
  vec4 displaced = peelFetchVolume(sourcePos);
  if (region == 3 && (sourceOutside || !peelFlapVisible(displaced)))
  {
    // Region 3: the flap only where it is visible, else what lies below.
    return peelFetchVolume(texPos);
  }
  source = sourceOutside ? 2 : 1;
  return displaced;
}

vec4 peelSampleVolume(vec3 texPos)
{
  return peelSample(texPos, g_peelSource);
}

vec4 peelSampleGradient(vec3 texPos)
{
  int source;
  return peelSample(texPos, source);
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
