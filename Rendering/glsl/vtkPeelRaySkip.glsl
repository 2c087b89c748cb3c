//PeelAway fills: replaces "++g_currentT;" (by "g_currentT += g_peelAdvance;" and this) in the ray caster's
// VTK::Terminate::Impl code. Ends the ray after the last box, and jumps over
// the empty stretches between the boxes (volume and templates) in whole
// steps, so that samples stay on the lattice.
    if (g_currentT > g_peelEnd + 1.0)
    {
      break;
    }
#if PEEL_COUNT == 1
    if (g_peelAdvance > 0.0 && g_currentT > g_peelGaps[0].x && g_currentT < g_peelGaps[0].y)
    {
      float jump = floor(g_peelGaps[0].y - g_currentT);
      g_dataPos += jump * g_dirStep;
      g_currentT += jump;
    }
#else
    for (int peelGap = 0; peelGap < PEEL_COUNT; ++peelGap)
    {
      vec2 gap = g_peelGaps[peelGap];
      if (g_peelAdvance > 0.0 && g_currentT > gap.x && g_currentT < gap.y)
      {
        float jump = floor(gap.y - g_currentT);
        g_dataPos += jump * g_dirStep;
        g_currentT += jump;
      }
    }
#endif
