//PeelAway fills: appended after the ray caster's "vec3 g_terminatePos;"
// (raw template, before every VTK:: tag is substituted). Forward
// declarations, so that computeLighting() and the main loop can call the
// template-aware functions defined further down.

// Where the value the last evaluation returned came from: 0 direct, 1
// displaced (flap), 2 empty (also while a sample is incomplete).
int g_peelSource = 0;

// Per-ray intervals in steps, as g_currentT counts them (set by the ray
// initialisation): the volume box, the template box grown by the
// gradient's reach ("near": only there does the template decide a sample),
// the gap between the volume and the template box that holds no material
// ((-1, -1) if none), and
// the last step that can hold material.
vec2 g_peelVolumeSpan = vec2(0.0);
vec2 g_peelNearSpan = vec2(-1.0);
vec2 g_peelGap = vec2(-1.0);
float g_peelEnd = 0.0;
// What the current main sample found, for the gradient's six fetches:
// whether it is near the template box; whether its neighbourhood (the
// gradient's reach) lies inside one region away from every region boundary,
// so that the neighbours need no template lookups ("fast"); that region; and
// its source position.
bool g_peelNear = false;
bool g_peelFast = false;
int g_peelFastRegion = 0;
vec3 g_peelSourcePos = vec3(0.0);
// The evaluation sequence of the current sample (see peelSampleVolume): the
// phase (0 the sample itself, 1 to 6 its gradient neighbours, 7 its
// compositing), whether the current point is evaluated again as region 0,
// whether this iteration completes the sample (1: the ray advances), and the
// sample's value and source while its neighbours are evaluated.
int g_peelPhase = 0;
bool g_peelRetry = false;
float g_peelAdvance = 1.0;
vec4 g_peelMainValue = vec4(0.0);
int g_peelMainSource = 0;
// The point evaluated in this iteration: its region and raw value.
int g_peelRegion = 0;
float g_peelValue = 0.0;
// The gradient's six neighbours by the full rule (+x, +y, +z, -x, -y, -z),
// evaluated after the sample where the full rule is needed.
vec3 g_peelForward = vec3(0.0);
vec3 g_peelBackward = vec3(0.0);

vec4 peelSampleVolume(vec3 texPos);
vec4 peelComputeGradient(in vec3 texPos, in int c, in sampler3D volume, in int index);
