//PeelAway fills: the start of vtkPeelRayLoop.glsl, which replaces the ray
// caster's sample loop in castRay() (raw template, "/// For all samples
// along the ray" to the loop's closing brace), after clipping and the depth
// test have set the ray's start. The proxy box is the union of the volume
// box and the part of the template boxes that the flaps can fill. Per ray,
// this computes where the ray meets the volume box and each template box
// (widened by the gradient's reach and a step: the stretch where the
// template can decide anything), moves the start to the first box the ray
// meets (on the stock mapper's sample lattice), and ends rays that meet no
// box.
  {
    vec2 volumeSpan = peelRayBox(g_dataPos, g_dirStep, in_texMin[0], in_texMax[0]);
    bool hitsVolume = volumeSpan.x <= volumeSpan.y && volumeSpan.y >= 0.0;
    float first = hitsVolume ? volumeSpan.x : 3.0e38;
    bool hitsAny = hitsVolume;
    for (int i = 0; i < PEEL_COUNT; ++i)
    {
      vec3 origin = (in_peelTexToTemplate[i] * vec4(g_dataPos, 1.0)).xyz;
      vec3 step = (in_peelTexToTemplate[i] * vec4(g_dirStep, 0.0)).xyz;
      vec3 reach = vec3(1.0 + in_peelGradientReach[i]);
      vec2 span = peelRayBox(origin, step, -reach, reach) + vec2(-1.0, 1.0);
      bool hits = span.x <= span.y && span.y >= 0.0;
      g_peelSpans[i] = hits ? span : vec2(3.0e38, -3.0e38);
      first = hits ? min(first, span.x) : first;
      hitsAny = hitsAny || hits;
    }
    g_peelVolumeSpan = volumeSpan;
    if (!hitsAny)
    {
      g_exit = true;
    }
    else
    {
      // Sample where the stock ray caster would, so that an untouched
      // region renders as without the peel: when the ray meets a template
      // box a step or more before the volume (volumeSpan.x > 0), on the
      // lattice that starts at the volume's entry; otherwise from the
      // rasterised start, as the stock ray does. Where the volume's entry
      // lies less than a step before the start (volumeSpan.x in (-1, 0)),
      // the rasterised start is kept too: re-anchoring on the entry there
      // moves samples further from the stock ray's (docs/ACCURACY.md,
      // "Sample lattice").
      float lattice = (hitsVolume && volumeSpan.x > 0.0) ? fract(volumeSpan.x) : 0.0;
      float jump = lattice + max(floor(first - lattice), 0.0);
      g_dataPos += jump * g_dirStep;
      g_currentT += jump;
      // The depth buffer may end the ray before the first box.
      g_exit = g_currentT > g_terminatePointMax;
    }
  }
