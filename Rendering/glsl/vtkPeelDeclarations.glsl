//PeelAway fills: appended after the ray caster's "vec3 g_terminatePos;"
// (raw template, before every VTK:: tag is substituted). Forward
// declarations, so that computeGradient() and the main loop can call the
// template-aware sampling functions defined further down.

// Where the last main sample came from: 0 direct, 1 displaced (flap), 2 empty.
int g_peelSource = 0;

// Ray interval through the union box that holds no material (in steps, as
// g_currentT counts them); (-1, -1) when there is none.
vec2 g_peelGap = vec2(-1.0);

vec4 peelSampleVolume(vec3 texPos);
vec4 peelSampleGradient(vec3 texPos);
