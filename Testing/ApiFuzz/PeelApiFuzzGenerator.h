// The generator of the API-sequence fuzzer: a seeded draw of step lines over
// the whole public API (the grammar is in docs/RELIABILITY.md). The generator
// keeps no state of the objects: a step names slots, and the executor skips a
// step whose slots are empty, so that any subset of a sequence is a valid
// sequence and a failing one can be shortened line by line.
#ifndef PeelApiFuzzGenerator_h
#define PeelApiFuzzGenerator_h

#include "PeelApiFuzzValues.h"

namespace peelfuzz
{
constexpr int ImageSlots = 5; // 0-2 volumes, 3-4 feature masks by convention
constexpr int PeelSlots = 10; // more than a stack's limit of 8
constexpr int VolumeSlots = 2;
constexpr int WindowSlots = 2;

/// The slots the lines so far fill, so that most steps name live objects
/// (the executor still skips any that do not).
struct Known
{
  bool Peels[PeelSlots] = {}, Volumes[VolumeSlots] = {}, Windows[WindowSlots] = {},
       Widgets[WindowSlots] = {};
  void Note(const std::string& line)
  {
    const Tokens t(line);
    auto in = [](int i, int n) { return i >= 0 && i < n; };
    if (t.S(2) != "new")
      return;
    if (t.S(0) == "peel" && in(t.I(1), PeelSlots))
      this->Peels[t.I(1)] = true;
    else if (t.S(0) == "vol" && in(t.I(1), VolumeSlots))
      this->Volumes[t.I(1)] = true;
    else if (t.S(0) == "win" && in(t.I(1), WindowSlots))
      this->Windows[t.I(1)] = true;
    else if (t.S(0) == "rep" && in(t.I(1), WindowSlots))
      this->Widgets[t.I(1)] = true;
  }
};

/// A slot: nine times in ten one that is filled, where there is one.
template <size_t N>
int Slot(Draw& d, const bool (&filled)[N])
{
  std::vector<int> live;
  for (size_t i = 0; i < N; ++i)
    if (filled[i])
      live.push_back(static_cast<int>(i));
  if (live.empty() || d.Chance(0.1))
    return d.Int(0, static_cast<int>(N) - 1);
  return live[d.Int(0, static_cast<int>(live.size()) - 1)];
}

inline std::string ImageStep(Draw& d, int slot)
{
  static const char* types[] = { "uchar", "char", "short", "ushort", "int", "uint", "float",
    "double" };
  static const char* defects[] = { "none", "none", "none", "none", "noscalars", "cellscalars",
    "toofew", "comp2", "comp3", "comp4", "empty", "flat", "zerospacing", "negspacing", "nanvalues",
    "hugespacing", "singulardirection", "turned", "mirrored" };
  static const int sizes[] = { 1, 2, 3, 8, 12, 16, 20 };
  return Line({ "image", I(slot), d.Pick(types), I(d.Pick(sizes)), I(d.Pick(sizes)),
    I(d.Pick(sizes)), D(d.Chance(0.8) ? 1.0 : d.Real(0.1, 3.0)), d.Pick(defects) });
}

inline std::string PeelStep(Draw& d, int p)
{
  switch (d.Int(0, 15))
  {
    case 0:
      return Line({ "peel", I(p), "new" });
    case 1:
      return Line({ "peel", I(p), "SetAngle", D(Value(d, -360, 360)) });
    case 2:
      return Line({ "peel", I(p), "SetTemplateResolution", I(d.Int(-2, 40)), I(d.Int(-2, 40)),
        I(d.Int(-2, 40)) });
    case 3:
      return Line({ "peel", I(p), "SetThesisRegions", I(d.Int(0, 1)) });
    case 4:
      return Line({ "peel", I(p), "SetTemplateType", I(d.Int(-1, 2)) });
    case 5:
      return Line({ "peel", I(p), "SetCurlFraction", D(Value(d, -0.5, 1.5)) });
    case 6:
      return Line({ "peel", I(p), "SetSurfacePoint", D(Value(d, -5, 25)), D(Value(d, -5, 25)),
        D(Value(d, -5, 25)) });
    case 7:
      return Line(
        { "peel", I(p), "SetNormal", D(Value(d, -1, 1)), D(Value(d, -1, 1)), D(Value(d, -1, 1)) });
    case 8:
      return Line({ "peel", I(p), "SetHalfExtents", D(Value(d, 0, 12)), D(Value(d, 0, 12)),
        D(Value(d, 0, 12)) });
    case 9:
      return Line({ "peel", I(p), "SetDepth", D(Value(d, -2, 12)) });
    case 10:
      return Line({ "peel", I(p), "SetOrientationMode", I(d.Int(-1, 3)) });
    case 11:
      return Line({ "peel", I(p), "SetTemplateMatrix", D(Value(d, -2, 2)), D(Value(d, -10, 20)) });
    case 12:
      return Line({ "peel", I(p), "SetBoxPosition", D(Value(d, -20, 20)), D(Value(d, -20, 20)),
        D(Value(d, -20, 20)) });
    case 13:
      return Line({ "peel", I(p), "SetBoxRotation", D(Value(d, -180, 180)), D(Value(d, -180, 180)),
        D(Value(d, -180, 180)) });
    case 14:
      return Line(
        { "peel", I(p), "SetBoxScale", D(Value(d, 0, 3)), D(Value(d, 0, 3)), D(Value(d, 0, 3)) });
    default:
      return Line({ "peel", I(p), "place", I(d.Int(0, 5)) });
  }
}

inline std::string VolumeStep(Draw& d, int v)
{
  const std::string vs = I(v);
  switch (d.Int(0, 25))
  {
    case 0:
      return Line({ "vol", vs, "new" });
    case 1:
    case 2:
      return Line({ "vol", vs, "input", I(d.Int(0, ImageSlots - 1)) });
    case 3:
    case 4:
      return Line({ "vol", vs, "AddPeel", I(d.Int(0, PeelSlots - 1)) });
    case 5:
      return Line({ "vol", vs, "RemovePeel", I(d.Int(0, PeelSlots - 1)) });
    case 6:
      return Line(
        { "vol", vs, d.Chance(0.5) ? "RemoveAllPeels" : "SetPeel", I(d.Int(0, PeelSlots - 1)) });
    case 7:
      return Line({ "vol", vs, "SetPeelEnabled", I(d.Int(0, 1)) });
    case 8:
      return Line({ "vol", vs, "SetSamplingMode", I(d.Int(-1, 2)) });
    case 9:
      return Line({ "vol", vs, "SetSmoothRegions", I(d.Int(0, 1)) });
    case 10:
      return Line({ "vol", vs, "SetAlignment", I(d.Int(-1, 2)) });
    case 11:
      return Line({ "vol", vs, "SetFeatureMask", I(d.Int(-1, ImageSlots - 1)) });
    case 12:
      return Line({ "vol", vs, "SetFeatureLabel", I(d.Chance(0.2) ? d.Int(-5, 300) : 1) });
    case 13:
      return Line({ "vol", vs, "SetEmptyValue", D(Value(d, -100, 300)) });
    case 14:
    {
      static const char* tfs[] = { "none", "phantom", "opaque", "transparent" };
      return Line({ "vol", vs, "PeeledTF", d.Pick(tfs) });
    }
    case 15:
      return Line({ "vol", vs, "shade", I(d.Int(0, 1)) });
    case 16:
      return Line({ "vol", vs, "gradientopacity", I(d.Int(0, 1)) });
    case 17:
      return Line({ "vol", vs, "blend", I(d.Int(0, 6)) });
    case 18:
      return Line({ "vol", vs, "preset", d.Chance(0.5) ? "phantom" : "mri" });
    case 19:
      return Line({ "vol", vs, "jitter", I(d.Int(0, 1)) });
    case 20:
      return Line({ "vol", vs, "mask", I(d.Int(-1, ImageSlots - 1)), I(d.Int(0, 1)) });
    case 21:
      // Isosurface values (isosurface blending): none to three, any value.
      return Line({ "vol", vs, "iso", I(d.Int(0, 3)), D(Value(d, -50, 300)), D(Value(d, -50, 300)),
        D(Value(d, -50, 300)) });
    case 22:
    {
      // The slice function (slice blending): none, a plane (any origin and
      // normal, a zero normal too) or a sphere.
      static const char* kinds[] = { "none", "plane", "sphere" };
      return Line({ "vol", vs, "slice", d.Pick(kinds), D(Value(d, -10, 50)), D(Value(d, -10, 50)),
        D(Value(d, -10, 50)), D(Value(d, -1, 1)), D(Value(d, -1, 1)), D(Value(d, -1, 1)) });
    }
    case 23:
    {
      // The transfer function mode: 1D, the phantom's 2D table, a table
      // that shows only high gradients, or a table over a second array.
      static const char* kinds[] = { "off", "phantom", "edges", "yaxis" };
      return Line({ "vol", vs, "tf2d", d.Pick(kinds) });
    }
    case 24:
      return Line({ "vol", vs, "components", d.Chance(0.5) ? "independent" : "dependent",
        D(d.Chance(0.7) ? d.Real(0, 1) : Value(d, -1, 2)) });
    default:
      return Line({ "vol", vs, "position", D(d.Real(-5, 5)), D(d.Real(-5, 5)), D(d.Real(-5, 5)) });
  }
}

inline std::string WindowStep(Draw& d, int w)
{
  const std::string ws = I(w);
  static const int sizes[][2] = { { 1, 1 }, { 2, 3 }, { 17, 13 }, { 64, 64 }, { 100, 80 },
    { 48, 96 } };
  switch (d.Int(0, 13))
  {
    case 0:
      return Line({ "win", ws, "new" });
    case 1:
    case 2:
      return Line({ "win", ws, "add", I(d.Int(0, VolumeSlots - 1)) });
    case 3:
      return Line({ "win", ws, "remove", I(d.Int(0, VolumeSlots - 1)) });
    case 4:
    {
      const int* s = d.Pick(sizes);
      return Line({ "win", ws, "size", I(s[0]), I(s[1]) });
    }
    case 5:
      return Line({ "win", ws, d.Chance(0.5) ? "release" : "finalize" });
    case 6:
      return Line({ "win", ws, "azimuth", D(d.Real(-180, 180)) });
    case 7:
      return Line({ "win", ws, "elevation", D(d.Real(-80, 80)) });
    case 8:
      return Line({ "win", ws, "zoom", D(d.Real(0.3, 3)) });
    case 9:
      return Line({ "win", ws, "parallel", I(d.Int(0, 1)) });
    case 10:
      return Line({ "win", ws, "clip" });
    case 11:
    {
      static const char* kinds[] = { "headlight", "camera", "scene", "positional" };
      return Line({ "win", ws, "light", d.Pick(kinds), D(d.Chance(0.5) ? 1.0 : d.Real(0.0, 2.0)) });
    }
    case 12:
      return d.Chance(0.5) ? Line({ "win", ws, "nolights" })
                           : Line({ "win", ws, "follow", I(d.Int(0, 1)) });
    default:
      return Line({ "win", ws, "reset" });
  }
}

inline std::string WidgetStep(Draw& d, int w, bool exists)
{
  const std::string ws = I(w);
  const std::string x = I(d.Int(-5, 105)), y = I(d.Int(-5, 105));
  switch (exists ? d.Int(0, 11) : 0)
  {
    case 0:
      return Line({ "rep", ws, "new", I(d.Int(0, VolumeSlots - 1)) });
    case 1:
    case 2:
      return Line({ "rep", ws, "click", x, y, I(d.Int(0, 1)) });
    case 3:
      return Line({ "rep", ws, "drag", x, y, I(d.Int(-5, 105)), I(d.Int(-5, 105)) });
    case 4:
    {
      static const char* keys[] = { "Up", "Down", "plus", "minus", "a", "Delete", "b", "q" };
      return Line({ "rep", ws, "key", d.Pick(keys) });
    }
    case 5:
      return Line({ "rep", ws, "animate", D(d.Real(0, 3)) });
    case 6:
      return Line({ "rep", ws, "StepAngle", D(Value(d, -90, 90)) });
    case 7:
      return Line({ "rep", ws, "StepDepth", D(Value(d, -5, 5)) });
    case 8:
      return Line({ "rep", ws, "PlaceWidget", D(Value(d, -5, 5)), D(Value(d, 10, 25)),
        D(Value(d, -5, 5)), D(Value(d, 10, 25)), D(Value(d, -5, 5)), D(Value(d, 10, 25)) });
    case 9:
      return Line({ "rep", ws, "multiple", I(d.Int(0, 1)) });
    case 10:
      return Line({ "rep", ws, "threshold", D(Value(d, 0, 1)) });
    default:
      return Line({ "rep", ws, "remove" });
  }
}

inline std::string MaskStep(Draw& d)
{
  static const char* kinds[] = { "good", "good", "wronggrid", "float", "empty" };
  return Line({ "mask", I(d.Int(3, ImageSlots - 1)), I(d.Int(0, 2)), d.Pick(kinds) });
}

/// One random step.
inline std::string Step(Draw& d, const Known& k)
{
  const int w = Slot(d, k.Windows);
  const int kind = d.Int(0, 99);
  if (kind < 22)
  {
    return Line({ "render", I(w), I(d.Int(1, 3)) });
  }
  if (kind < 36)
  {
    return PeelStep(d, Slot(d, k.Peels));
  }
  if (kind < 52)
  {
    return VolumeStep(d, Slot(d, k.Volumes));
  }
  if (kind < 62)
  {
    return WindowStep(d, w);
  }
  if (kind < 70)
  {
    return ImageStep(d, d.Int(0, 2));
  }
  if (kind < 74)
  {
    return MaskStep(d);
  }
  if (kind < 80)
  {
    return Line({ "pick", I(w), I(d.Int(-5, 105)), I(d.Int(-5, 105)),
      d.Chance(0.5) ? "display" : "segment" });
  }
  if (kind < 92)
  {
    return WidgetStep(d, w, k.Widgets[w] || d.Chance(0.3));
  }
  if (kind < 96)
  {
    return Line({ "deform", I(d.Int(0, 2)), I(d.Int(0, PeelSlots - 1)), I(d.Int(0, 9)),
      D(Value(d, -1, 1)), D(Value(d, -1, 1)), D(Value(d, -1, 1)), I(d.Int(0, 1)),
      I(d.Int(-1, ImageSlots - 1)), I(1 << 17), I(d.Int(0, 1)) });
  }
  return Line({ "place", I(w), I(d.Int(0, VolumeSlots - 1)), I(d.Int(0, PeelSlots - 1)),
    I(d.Int(-1, ImageSlots - 1)), I(d.Chance(0.8) ? 1 : d.Int(-2, 300)), I(d.Int(0, 1)),
    I(d.Int(0, 1)) });
}

/// A sequence: a scene that renders (a phantom, a peel on it, a window),
/// then count random steps.
inline std::vector<std::string> Sequence(uint64_t seed, int count)
{
  Draw d(seed);
  std::vector<std::string> lines = { "image 0 phantom 16 16 16 1 none", "peel 0 new",
    "peel 0 place 0", "vol 0 new", "vol 0 input 0", "vol 0 AddPeel 0", "win 0 new", "win 0 add 0",
    "win 0 size 64 64", "win 0 reset", "render 0 1" };
  if (d.Chance(0.5))
  {
    // A second window, sharing the peel or the volume.
    lines.insert(lines.end(),
      { "vol 1 new", "vol 1 input 0", "vol 1 AddPeel 0", "win 1 new",
        d.Chance(0.5) ? "win 1 add 1" : "win 1 add 0", "win 1 reset" });
  }
  Known known;
  for (const std::string& line : lines)
    known.Note(line);
  for (int i = 0; i < count; ++i)
  {
    lines.push_back(Step(d, known));
    known.Note(lines.back());
    // A new volume gets an input, as it does in an application.
    if (lines.back().compare(0, 4, "vol ") == 0 && lines.back().find(" new") != std::string::npos)
      lines.push_back(lines.back().substr(0, 6) + "input " + I(d.Int(0, 2)));
  }
  return lines;
}
}

#endif
