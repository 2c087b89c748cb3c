//PeelAway fills: inserted before the ray caster's "/// For all samples
// along the ray" in castRay() (raw template), after clipping and the depth
// test have set the ray's start. The proxy box is the union of the volume
// and template boxes. Per ray, this computes where the ray meets the volume
// box and each template box, moves the start to the first box the ray meets
// (on the stock mapper's sample lattice), records the stretches between the
// boxes that no box holds for vtkPeelRaySkip.glsl, and ends rays that meet
// no box.
  {
    vec2 volumeSpan = peelRayBox(g_dataPos, g_dirStep, in_texMin[0], in_texMax[0]);
    bool hitsVolume = volumeSpan.x <= volumeSpan.y && volumeSpan.y >= 0.0;
    // The spans of the boxes the ray meets (x > y: none), the volume's first.
    vec2 spans[PEEL_COUNT + 1];
    spans[0] = hitsVolume ? volumeSpan : vec2(1.0, -1.0);
    float first = hitsVolume ? volumeSpan.x : 3.0e38;
    float last = hitsVolume ? volumeSpan.y : -3.0e38;
    bool hitsAny = hitsVolume;
    for (int i = 0; i < PEEL_COUNT; ++i)
    {
      vec3 origin = (in_peelTexToTemplate[i] * vec4(g_dataPos, 1.0)).xyz;
      vec3 step = (in_peelTexToTemplate[i] * vec4(g_dirStep, 0.0)).xyz;
      vec2 span = peelRayBox(origin, step, vec3(-1.0), vec3(1.0));
      bool hits = span.x <= span.y && span.y >= 0.0;
      spans[i + 1] = hits ? span : vec2(1.0, -1.0);
      first = hits ? min(first, span.x) : first;
      last = hits ? max(last, span.y) : last;
      hitsAny = hitsAny || hits;
    }
    g_peelVolumeSpan = volumeSpan;
    for (int i = 0; i < PEEL_COUNT; ++i)
    {
      g_peelGaps[i] = vec2(-1.0);
    }
    if (!hitsAny)
    {
      g_exit = true;
    }
    else
    {
      g_peelEnd = last;
      // Sample where the stock ray caster would, so that an untouched
      // region renders as without the peel: when the ray meets a template
      // box a step or more before the volume (volumeSpan.x > 0), on the
      // lattice that starts at the volume's entry; otherwise from the
      // rasterised start, as the stock ray does. (Measured: the stock image
      // up to one 8-bit level in all but 0.01% of the pixels in
      // TestPeelVolumeMapperStock; taking the volume's entry for
      // volumeSpan.x in (-1, 0) too made it worse, 0.2% up to 10 levels.)
      float lattice = (hitsVolume && volumeSpan.x > 0.0) ? fract(volumeSpan.x) : 0.0;
      float jump = lattice + max(floor(first - lattice), 0.0);
      g_dataPos += jump * g_dirStep;
      g_currentT += jump;
      // The depth buffer may end the ray before the first box.
      g_exit = g_currentT > g_terminatePointMax;
      // The gaps: the spans in order of entry (missed boxes last), then the
      // stretches between the part of the ray reached so far and the next
      // entry (one peel: the stretch between the two boxes, if any).
#if PEEL_COUNT == 1
      bool both = hitsVolume && spans[1].x <= spans[1].y;
      g_peelGaps[0] = (both && volumeSpan.y < spans[1].x) ? vec2(volumeSpan.y, spans[1].x)
        : ((both && spans[1].y < volumeSpan.x) ? vec2(spans[1].y, volumeSpan.x) : vec2(-1.0));
#else
      for (int pass = 0; pass < PEEL_COUNT; ++pass)
      {
        for (int i = 0; i < PEEL_COUNT; ++i)
        {
          vec2 a = spans[i];
          vec2 b = spans[i + 1];
          bool swap = (b.x <= b.y ? b.x : 3.0e38) < (a.x <= a.y ? a.x : 3.0e38);
          spans[i] = swap ? b : a;
          spans[i + 1] = swap ? a : b;
        }
      }
      float reached = spans[0].y;
      for (int i = 0; i < PEEL_COUNT; ++i)
      {
        vec2 span = spans[i + 1];
        bool hits = span.x <= span.y;
        g_peelGaps[i] = (hits && span.x > reached) ? vec2(reached, span.x) : vec2(-1.0);
        reached = hits ? max(reached, span.y) : reached;
      }
#endif
    }
  }
