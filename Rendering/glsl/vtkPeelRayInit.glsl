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
    // A ray the rasteriser starts on the volume box's own face (where the
    // proxy box shares it) is one the stock ray caster draws, even where
    // it only grazes the box and the interval test, in float, misses it.
    vec3 rasterised = g_dataPos - g_rayJitter;
    vec3 beyond = max(in_texMin[0] - rasterised, rasterised - in_texMax[0]);
    bool onVolumeFace = max(max(beyond.x, beyond.y), beyond.z) <= 1.0e-5;
    bool hitsVolume = (volumeSpan.x <= volumeSpan.y && volumeSpan.y >= 0.0) || onVolumeFace;
    // How far this ray's start was advanced past the rasterised one, in
    // steps (g_rayJitter: a whole step, or the noise's fraction of one).
    float jitter = dot(g_rayJitter, g_dirStep) / dot(g_dirStep, g_dirStep);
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
    g_peelInVolume = hitsVolume && volumeSpan.x <= g_terminatePointMax;
    if (!hitsAny)
    {
      g_exit = true;
    }
    else
    {
      // Sample where the stock ray caster would, so that an untouched
      // region renders as without the peel. The stock ray starts where it
      // enters the volume box (or at the near plane), advanced by
      // g_rayJitter: a whole step without jittering, the noise texture's
      // fraction of one with it. This ray started where it entered the
      // grown proxy box, advanced by the same. Where the volume box's entry
      // lies behind the grown box's (both computed here, so that a face
      // they share gives the same value to the last bit, whatever the
      // rasteriser's rounding of the start) and behind the start, samples
      // go on the stock ray's lattice; elsewhere the two rays start at one
      // point, and the rasterised start is kept.
      vec2 proxySpan = peelRayBox(g_dataPos, g_dirStep, in_peelRayBoxMin, in_peelRayBoxMax);
      float entry = volumeSpan.x + jitter;
      bool behind = hitsVolume && volumeSpan.x > proxySpan.x && entry > 0.0;
      float lattice = behind ? fract(entry) : 0.0;
      float jump = lattice + max(floor(first - lattice), 0.0);
      g_peelFirstT = hitsVolume ? (behind ? entry : 0.0) : -3.0e38;
      g_dataPos += jump * g_dirStep;
      g_currentT += jump;
      // The depth buffer may end the ray before the first box.
      g_exit = g_currentT > g_terminatePointMax;
    }
  }
