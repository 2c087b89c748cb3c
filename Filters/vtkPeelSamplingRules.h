/**
 * @file vtkPeelSamplingRules.h
 * @brief VTK-free template-aware sampling rules (docs/DESIGN.md §3.3): the CPU
 * twin of Rendering/glsl/vtkPeelSampling.glsl, written with GLM.
 *
 * f'(p) for a stack of peels as vtkPeelDeformFilter, vtkPeelPicker and the
 * unit tests evaluate it; the shader evaluates the same rules on the GPU.
 * TestPeelVolumeMapperSamples compares the two sample by sample (the
 * shader's PEEL_DEBUG_SAMPLES output against SampleTrace).
 *
 * Correspondence, GLSL (vtkPeelSampling.glsl, vtkPeelShading.glsl) <-> C++:
 *
 *   peelMaxAbs(u) - 1.0 <= 0.0      <-> InBox(u) (vtkPeelMath.h)
 *   peelRegion(k, u, s)             <-> Classify(u, s), ThesisRegions (vtkPeelMath.h)
 *   peelLocate(k, texPos, u, pos)   <-> LocateStage(stage, p, u, smooth, feature, from)
 *   texture3D / texelFetch of the template <-> FetchTemplate
 *   peelFeatureDistance(texPos)     <-> the feature callback (vtkPeelImageInterpolator)
 *   peelLocate's PEEL_FEATURE part  <-> FeatureAlignedRegion
 *   moved / empty selects on region <-> SourceForRegion
 *   g_peelSource, g_peelMainSource  <-> SampleSource (0 Direct, 1 Displaced, 2 Empty)
 *   peelSampleVolume's descent      <-> detail::SampleStage (stage k, then k - 1 ...)
 *   peelComputeOpacity's retry      <-> SampleStage's region-3 branch (visible)
 *   peelStockSample, peelOutsideVolume <-> SampleStage at k < 0 (the volume callback)
 *   PEEL_DEBUG_SAMPLES capture      <-> SampleTrace
 *
 * Where they differ by construction:
 *  - The shader is iterative, the C++ recursive. GLSL has no recursion, and
 *    a texture fetch behind a branch slows the whole ray loop on SIMD
 *    rasterisers, so the shader makes one template evaluation and one volume
 *    fetch per iteration of the ray loop and keeps the descent in globals
 *    (g_peelPos, g_peelStage, g_peelLayered, g_peelForced); SampleStage
 *    recurses over the stages. Both try the same things in the same order:
 *    the highest stage whose box holds the point first, a region-3 flap
 *    before what lies below it, the deepest region-3 stage retried first.
 *  - Visibility of a region-3 flap: visible(value) here, the composited
 *    opacity being 0 there (the caller passes the transfer function's
 *    support).
 *  - Outside the volume: the volume callback here; the shader decides it
 *    from the ray's interval away from the boxes (as the stock ray ends).
 *  - The shader works in float and in texture coordinates, this in double
 *    and data space. Its analytic mode (PEEL_ANALYTIC, the exact inverse
 *    without a template) and its gradient, stretch and boundary-distance
 *    functions (speed only: they choose between equal results) have no twin
 *    here.
 */

#ifndef vtkPeelSamplingRules_h
#define vtkPeelSamplingRules_h

#include "vtkPeelMath.h"

#include <glm/glm.hpp>

#include <vector>

#include <type_traits>

namespace vtkPeelMath
{

/**
 * What a template-aware sample reads (docs/DESIGN.md §3.3), decided from the
 * template at u' = M^-1 p.
 */
enum class SampleSource : int
{
  Direct = 0,    ///< f(p): outside the box or untouched
  Displaced = 1, ///< f(p_s): flap material
  Empty = 2,     ///< the cut: transparent, reads as the empty value
  Layered = 3    ///< region 3: f(p_s) where it is visible, else f(p)
};

/// The source decision for region A (nearest) of the template.
inline SampleSource SourceForRegion(int region)
{
  switch (region)
  {
    case Flap:
      return SampleSource::Displaced;
    case Vacated:
      return SampleSource::Empty;
    case FlapOver:
      return SampleSource::Layered;
    default:
      return SampleSource::Direct;
  }
}

/**
 * A template on the CPU: n points per axis of (D, A), x fastest, spanning
 * [-1, 1]^3 (the layout of vtkPeelTemplateSource's output).
 */
struct TemplateGrid
{
  const float* Values = nullptr;
  glm::ivec3 Size = glm::ivec3(0);
};

/**
 * Reads the template at u' (inside the box): D trilinearly interpolated, A
 * from the nearest grid point, as the shader does (D is smooth, A is a
 * category and must never be blended).
 */
inline void FetchTemplate(
  const TemplateGrid& grid, const glm::dvec3& u, glm::dvec3& displacement, int& region)
{
  const glm::dvec3 g =
    glm::clamp(TemplateGridIndex(u, grid.Size), glm::dvec3(0.0), glm::dvec3(grid.Size - 1));
  const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(g)), grid.Size - 2);
  const glm::dvec3 f = g - glm::dvec3(i0);
  auto at = [&](int i, int j, int k)
  {
    return grid.Values +
      4 *
      (static_cast<long long>(i) +
        grid.Size.x * (static_cast<long long>(j) + static_cast<long long>(grid.Size.y) * k));
  };
  displacement = glm::dvec3(0.0);
  for (int corner = 0; corner < 8; ++corner)
  {
    const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
    const double w = (di ? f.x : 1.0 - f.x) * (dj ? f.y : 1.0 - f.y) * (dk ? f.z : 1.0 - f.z);
    const float* v = at(i0.x + di, i0.y + dj, i0.z + dk);
    displacement += w * glm::dvec3(v[0], v[1], v[2]);
  }
  const glm::ivec3 nearest =
    glm::clamp(glm::ivec3(glm::floor(g + 0.5)), glm::ivec3(0), grid.Size - 1);
  region = static_cast<int>(at(nearest.x, nearest.y, nearest.z)[3] + 0.5f);
}

/// No feature of interest: every point lies outside it.
struct NoFeature
{
  double operator()(const glm::dvec3&) const { return 1.0; }
};

/**
 * Feature-aligned peeling (thesis Eq. 3.5): the region of a point in the
 * box once the feature is taken into account. insideHere and insideSource
 * say whether the point and its source lie in the feature. The feature is
 * never displaced (region 0); displaced material whose source lies in the
 * feature is empty (region 2; over untouched material, region 3, what lies
 * below shows: region 0).
 */
inline int FeatureAlignedRegion(int region, bool insideHere, bool insideSource)
{
  const bool moved = region == Flap || region == FlapOver;
  if (insideHere)
  {
    return Untouched;
  }
  if (moved && insideSource)
  {
    return region == FlapOver ? Untouched : Vacated;
  }
  return region;
}

/**
 * One peel of a stack (docs/DESIGN.md §3.5, several peels at once): its
 * template-to-data matrix M, M^-1, its template grid and whether region 3
 * reads as 1 (the thesis's regions).
 */
struct PeelStage
{
  glm::dmat4 DataToTemplate = glm::dmat4(1.0);
  glm::dmat4 TemplateToData = glm::dmat4(1.0);
  TemplateGrid Grid;
  bool ThesisRegions = false;
};

/**
 * The stages moved into another frame of the same points, dataToFrame
 * taking data space there (for an image with a direction matrix, its grid
 * space, where its values are read): each M becomes dataToFrame * M.
 */
inline std::vector<PeelStage> StagesInFrame(
  std::vector<PeelStage> stages, const glm::dmat4& dataToFrame)
{
  const glm::dmat4 frameToData = glm::inverse(dataToFrame);
  for (PeelStage& stage : stages)
  {
    stage.TemplateToData = dataToFrame * stage.TemplateToData;
    stage.DataToTemplate = stage.DataToTemplate * frameToData;
  }
  return stages;
}

/**
 * The region of data point p at one stage, inside its box (u = M^-1 p, in
 * [-1, 1]^3), the shader's peelLocate: A from the template (the nearest grid
 * point, or with smoothRegions the region tests on (u, u + D)), aligned with
 * the feature if one is given; from is where a displaced value comes from,
 * M (u + D) in data space.
 */
template <typename Feature = NoFeature>
int LocateStage(const PeelStage& stage, const glm::dvec3& p, const glm::dvec3& u,
  bool smoothRegions, const Feature& feature, glm::dvec3& from)
{
  int region;
  glm::dvec3 displacement;
  FetchTemplate(stage.Grid, u, displacement, region);
  if (smoothRegions)
  {
    // Regions from the interpolated source position: boundaries between
    // texels, as the shader's smooth mode decides them.
    region = Classify(u, u + displacement);
    if (stage.ThesisRegions && region == FlapOver)
    {
      region = Flap;
    }
  }
  from = glm::dvec3(stage.TemplateToData * glm::dvec4(u + displacement, 1.0));
  // feature(q): signed distance to the feature's surface, negative inside.
  if (!std::is_same<Feature, NoFeature>::value)
  {
    region = FeatureAlignedRegion(region, feature(p) < 0.0, feature(from) < 0.0);
  }
  return region;
}

/**
 * What a CPU sample found besides its value, for comparison with the
 * shader's PEEL_DEBUG_SAMPLES output: the highest stage whose box holds p
 * (-1: none) and its region there (LocateStage), and where the descent
 * ended: the point whose volume value the sample reads, or where it was
 * found empty.
 */
struct SampleTrace
{
  int Stage = -1;
  int Region = Untouched;
  glm::dvec3 Position = glm::dvec3(0.0);
};

namespace detail
{
/**
 * f_k(p): the volume seen through stages 0..k of a stack, each applied to
 * what the stages below it show (f_-1 = f). kind says where the value came
 * from: Displaced if any stage on the way moved it; at is where the descent
 * ended (the point read, or found empty).
 */
template <typename VolumeFetch, typename Visible, typename Feature>
double SampleStage(int k, const glm::dvec3& p, const PeelStage* stages, double emptyValue,
  const VolumeFetch& volume, const Visible& visible, bool smoothRegions, const Feature& feature,
  SampleSource& kind, glm::dvec3& at)
{
  if (k < 0)
  {
    // f outside the volume is empty.
    at = p;
    double v;
    if (volume(p, v))
    {
      kind = SampleSource::Direct;
      return v;
    }
    kind = SampleSource::Empty;
    return emptyValue;
  }
  const PeelStage& stage = stages[k];
  const glm::dvec3 u = glm::dvec3(stage.DataToTemplate * glm::dvec4(p, 1.0));
  if (!InBox(u))
  {
    return SampleStage(
      k - 1, p, stages, emptyValue, volume, visible, smoothRegions, feature, kind, at);
  }
  glm::dvec3 from;
  const int region = LocateStage(stage, p, u, smoothRegions, feature, from);
  const SampleSource rule = SourceForRegion(region);
  if (rule == SampleSource::Empty)
  {
    at = p;
    kind = SampleSource::Empty;
    return emptyValue;
  }
  if (rule == SampleSource::Direct)
  {
    return SampleStage(
      k - 1, p, stages, emptyValue, volume, visible, smoothRegions, feature, kind, at);
  }
  const double moved =
    SampleStage(k - 1, from, stages, emptyValue, volume, visible, smoothRegions, feature, kind, at);
  kind = kind == SampleSource::Empty ? kind : SampleSource::Displaced;
  // Region 3: the flap only where it is visible, else what lies below.
  if (rule == SampleSource::Layered && (kind == SampleSource::Empty || !visible(moved)))
  {
    return SampleStage(
      k - 1, p, stages, emptyValue, volume, visible, smoothRegions, feature, kind, at);
  }
  return moved;
}
} // namespace detail

/**
 * The template-aware sampling function f'(p) of docs/DESIGN.md §3.3 for a stack
 * of count peels, on the CPU. Stage k applies to what stages 0..k-1 show:
 * the later peel samples through the earlier ones, so a later peel can open
 * the floor (or the flap) of an earlier one. volume(p) returns f at data
 * point p and whether p is inside the volume; visible(value) says whether
 * the transfer function gives displaced material opacity (region 3). Empty
 * samples return emptyValue and set *source to Empty. With smoothRegions
 * each region comes from the region tests on (u', u' + D) instead of the
 * nearest grid point. feature(q), if given, is the signed distance of data
 * point q to a feature of interest (negative inside): every peel is then
 * aligned with the feature (FeatureAlignedRegion). trace, if given, receives
 * what the sample found besides its value (SampleTrace).
 */
template <typename VolumeFetch, typename Visible, typename Feature = NoFeature>
double SamplePeeledStack(const glm::dvec3& p, const PeelStage* stages, int count, double emptyValue,
  const VolumeFetch& volume, const Visible& visible, SampleSource* source = nullptr,
  bool smoothRegions = false, const Feature& feature = Feature(), SampleTrace* trace = nullptr)
{
  SampleSource kind = SampleSource::Direct;
  glm::dvec3 at = p;
  const double value = detail::SampleStage(
    count - 1, p, stages, emptyValue, volume, visible, smoothRegions, feature, kind, at);
  if (source)
  {
    *source = kind;
  }
  if (trace)
  {
    // The stage the shader's descent meets first, and its region.
    trace->Stage = -1;
    trace->Region = Untouched;
    for (int k = count - 1; k >= 0 && trace->Stage < 0; --k)
    {
      const glm::dvec3 u = glm::dvec3(stages[k].DataToTemplate * glm::dvec4(p, 1.0));
      if (InBox(u))
      {
        glm::dvec3 from;
        trace->Stage = k;
        trace->Region = LocateStage(stages[k], p, u, smoothRegions, feature, from);
      }
    }
    trace->Position = at;
  }
  return value;
}

/**
 * The template-aware sampling function f'(p) of docs/DESIGN.md §3.3 for one
 * peel, on the CPU (SamplePeeledStack with one stage). With thesisRegions
 * region 3 reads as 1 in smooth mode (the template holds the regions
 * otherwise).
 */
template <typename VolumeFetch, typename Visible, typename Feature = NoFeature>
double SamplePeeled(const glm::dvec3& p, const glm::dmat4& dataToTemplate,
  const glm::dmat4& templateToData, const TemplateGrid& grid, double emptyValue,
  const VolumeFetch& volume, const Visible& visible, SampleSource* source = nullptr,
  bool smoothRegions = false, bool thesisRegions = false, const Feature& feature = Feature())
{
  PeelStage stage;
  stage.DataToTemplate = dataToTemplate;
  stage.TemplateToData = templateToData;
  stage.Grid = grid;
  stage.ThesisRegions = thesisRegions;
  return SamplePeeledStack(
    p, &stage, 1, emptyValue, volume, visible, source, smoothRegions, feature);
}

} // namespace vtkPeelMath

#endif
// VTK-HeaderTest-Exclude: vtkPeelSamplingRules.h
