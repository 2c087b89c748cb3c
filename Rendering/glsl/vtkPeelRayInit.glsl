//PeelAway fills: inserted before the ray caster's "/// For all samples
// along the ray" in castRay() (raw template), after clipping and the depth
// test have set the ray's start. The proxy box is the union of the volume
// and template boxes; this moves the start to the first box the ray meets
// (on the stock mapper's sample lattice),
// records the gap between the two boxes for vtkPeelRaySkip.glsl, and ends
// rays that meet neither box.
  {
    vec2 volumeSpan = peelRayBox(g_dataPos, g_dirStep, in_texMin[0], in_texMax[0]);
    vec2 templateSpan = peelRayBox((in_peelTexToTemplate * vec4(g_dataPos, 1.0)).xyz,
      (in_peelTexToTemplate * vec4(g_dirStep, 0.0)).xyz, vec3(-1.0), vec3(1.0));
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
      // Sample where the stock ray caster would: on the lattice that starts
      // at the volume's entry (when the ray starts outside the volume), so
      // that an untouched region renders exactly as without the peel.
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

