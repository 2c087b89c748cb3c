//PeelAway fills: replaces "++g_currentT;" (by "g_currentT += g_peelAdvance;" and this) in the ray caster's
// VTK::Terminate::Impl code. Ends the ray after the last box, and jumps over
// the empty gap between the volume box and the template box in whole steps,
// so that samples stay on the lattice.
    if (g_currentT > g_peelEnd + 1.0)
    {
      break;
    }
    if (g_peelAdvance > 0.0 && g_currentT > g_peelGap.x && g_currentT < g_peelGap.y)
    {
      float jump = floor(g_peelGap.y - g_currentT);
      g_dataPos += jump * g_dirStep;
      g_currentT += jump;
    }
