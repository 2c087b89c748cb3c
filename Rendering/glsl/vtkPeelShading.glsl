//PeelAway fills: inserted before the ray caster's "uniform float in_scale;"
// (raw template), after vtkPeelSampling.glsl. Replaces the main loop's
// computeOpacity(scalar) and, with a separate peel transfer function,
// computeColor(scalar, opacity): empty samples are transparent, flap material
// may use its own colour and opacity (thesis Fig. 5.2).

#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
// in_peelTransferFunction (sampler2D): colour and unit-distance opacity of
// flap material over the volume's scalar range, a custom uniform.
vec4 peelTransfer(vec4 scalar)
{
  return texture2D(in_peelTransferFunction, vec2(scalar.w, 0.0));
}
#endif

float peelComputeOpacity(vec4 scalar)
{
  if (g_peelSource == 2)
  {
    return 0.0;
  }
#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
  if (g_peelSource == 1)
  {
    // The table holds unit-distance opacity; correct it for the step as the
    // ray caster's own opacity table does.
    float alpha = peelTransfer(scalar).a;
    return 1.0 - pow(1.0 - alpha, in_sampleDistance / in_peelOpacityUnitDistance);
  }
#endif
  return computeOpacity(scalar);
}

vec4 peelComputeColor(vec4 scalar, float opacity)
{
#ifdef PEEL_SEPARATE_TRANSFER_FUNCTION
  if (g_peelSource == 1)
  {
    vec4 color = vec4(peelTransfer(scalar).rgb, opacity);
#ifdef PEEL_SHADE
    return clamp(computeLighting(color, 0, 0.0), 0.0, 1.0);
#else
    return clamp(color, 0.0, 1.0);
#endif
  }
#endif
  return computeColor(scalar, opacity);
}
