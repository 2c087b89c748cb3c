//PeelAway fills: inserted before the ray caster's "/// For all samples
// along the ray" in castRay() (raw template), after clipping and the depth
// test have set the ray's start. The proxy box is the union of the volume
// and template boxes. Per ray, this computes where the ray meets the volume
// box, the template box and its neighbourhood (so that the loop does
// template work only there), moves the start to the first box the ray meets
// (on the stock mapper's sample lattice), records the gap between the boxes
// for vtkPeelRaySkip.glsl, and ends rays that meet neither box.
  {
    vec3 rayOriginTemplate = (in_peelTexToTemplate * vec4(g_dataPos, 1.0)).xyz;
    vec3 rayStepTemplate = (in_peelTexToTemplate * vec4(g_dirStep, 0.0)).xyz;
    vec2 volumeSpan = peelRayBox(g_dataPos, g_dirStep, in_texMin[0], in_texMax[0]);
    vec2 templateSpan = peelRayBox(rayOriginTemplate, rayStepTemplate, vec3(-1.0), vec3(1.0));
    vec3 near = vec3(1.0 + in_peelNearMargin);
    g_peelNearSpan = peelRayBox(rayOriginTemplate, rayStepTemplate, -near, near);
    g_peelVolumeSpan = volumeSpan;
    bool hitsVolume = volumeSpan.x <= volumeSpan.y && volumeSpan.y >= 0.0;
    bool hitsTemplate = templateSpan.x <= templateSpan.y && templateSpan.y >= 0.0;
    if (!hitsVolume && !hitsTemplate)
    {
      g_exit = true;
    }
    else
    {
      float first = hitsVolume ? (hitsTemplate ? min(volumeSpan.x, templateSpan.x) : volumeSpan.x)
                               : templateSpan.x;
      g_peelEnd = hitsVolume ? (hitsTemplate ? max(volumeSpan.y, templateSpan.y) : volumeSpan.y)
                             : templateSpan.y;
      // Sample where the stock ray caster would, so that an untouched
      // region renders as without the peel: when the ray meets the
      // template box a step or more before the volume (volumeSpan.x > 0),
      // on the lattice that starts at the volume's entry; otherwise from the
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
      if (hitsVolume && hitsTemplate)
      {
        if (volumeSpan.y < templateSpan.x)
        {
          g_peelGap = vec2(volumeSpan.y, templateSpan.x);
        }
        else if (templateSpan.y < volumeSpan.x)
        {
          g_peelGap = vec2(templateSpan.y, volumeSpan.x);
        }
      }
    }
  }

