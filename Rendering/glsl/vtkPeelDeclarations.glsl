//PeelAway fills: appended after the ray caster's tag for its custom
// uniforms, CustomUniforms::Dec (raw template, before every VTK:: tag is
// substituted; a tag is never written out in this text, where the mapper
// would substitute it too). Forward
// declarations, so that computeLighting() and the main loop can call the
// template-aware functions defined further down. PEEL_COUNT peels (stages)
// are applied, one after the other (vtkPeelStack).

// Where the value the last evaluation returned came from: 0 direct, 1
// displaced (flap of any peel), 2 empty (also while a sample is incomplete).
int g_peelSource = 0;

// Per-ray intervals in steps, as g_currentT counts them (set by the ray
// initialisation): the volume box, and for each peel the stretch of the ray
// where its template can decide anything (its box widened by the
// gradient's reach and a step; (3e38, -3e38) where the ray misses it).
vec2 g_peelVolumeSpan = vec2(0.0);
// Whether the ray meets the volume box before the depth buffer ends it:
// the stock ray caster draws a fragment only there.
bool g_peelInVolume = false;
// The step at which the stock ray takes its first sample (-3e38: it has
// none). The stock ray takes that sample wherever it lies, even past the
// volume box on a ray that grazes it (its exit test comes after the
// sample), so this one is not empty even there.
float g_peelFirstT = -3.0e38;
// Whether any sample of the ray has taken part in a reduction (maximum,
// minimum, average, additive) or in isosurface blending: a ray beside the
// volume without one draws nothing.
bool g_peelCounted = false;
vec2 g_peelSpans[PEEL_COUNT];
// What the current main sample found, for the gradient's six fetches:
// whether it is near a template box (only there does a template decide
// anything); whether its neighbourhood (the gradient's reach) lies inside
// one region of every peel, away from every region boundary, so that the
// neighbours need no template lookups ("fast"); its source position; and
// the peels that displaced it (bit k: stage k), whose gradient transforms
// carry its gradient.
bool g_peelNear = false;
bool g_peelFast = false;
vec3 g_peelSourcePos = vec3(0.0);
int g_peelMainMoved = 0;
// The evaluation sequence of the current sample (see peelSampleVolume): the
// phase (0 the sample itself, 1 to 6 its gradient neighbours, 7 its
// compositing); whether this iteration completes the sample (1: the ray
// advances); and the sample's value and source while its neighbours are
// evaluated.
int g_peelPhase = 0;
float g_peelAdvance = 1.0;
vec4 g_peelMainValue = vec4(0.0);
int g_peelMainSource = 0;
// The descent of one point through the peels, which may take several
// iterations: whether the next iteration goes on with it (the position and
// the highest stage still to apply), whether it is a new point, the
// region-3 stages passed that showed the flap (g_peelLayered) and those
// taken as region 0 after their flap showed nothing (g_peelForced, bit k:
// stage k), whether a stage displaced it, and which stages did.
bool g_peelContinue = false;
bool g_peelNewPoint = true;
vec3 g_peelPos = vec3(0.0);
int g_peelStage = 0;
int g_peelLayered = 0;
int g_peelForced = 0;
bool g_peelDisplaced = false;
int g_peelMoved = 0;
// The raw value of the point evaluated in this iteration, and the
// gradient's six neighbours by the full rule (+x, +y, +z, -x, -y, -z),
// evaluated after the sample where the full rule is needed: of the first
// component (one component, or dependent ones, which the ray caster lights
// by their first), or of every independent component (each with its own
// gradient: column a of the neighbours holds axis a's values of all
// components, and peelNeighbours picks one component's three).
#ifndef PEEL_INDEPENDENT
float g_peelValue = 0.0;
vec3 g_peelForward = vec3(0.0);
vec3 g_peelBackward = vec3(0.0);
#define PEEL_STORED_VALUE(v) v.r
#define peelNeighbours(n, c) n
#else
vec4 g_peelValue = vec4(0.0);
mat3x4 g_peelForward = mat3x4(0.0);
mat3x4 g_peelBackward = mat3x4(0.0);
#define PEEL_STORED_VALUE(v) v
#define peelNeighbours(n, c) transpose(n)[c]
#endif

vec4 peelSampleVolume(vec3 texPos);
vec4 peelStockSample(vec3 texPos);
float peelStockOpacity(vec4 scalar);
vec2 peelNextStretch(float t);
vec4 peelComputeGradient(in vec3 texPos, in int c, in sampler3D volume, in int index);
