// The per-row work of vtkPeelDeformFilter: f' (docs/DESIGN.md §3.3) at every
// output point of a row, for vtkSMPTools. Private to the filter.
#ifndef vtkPeelDeformWorker_h
#define vtkPeelDeformWorker_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPeelComponentRule.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelMath.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace vtkPeelDeformWorker
{
using VolumeInterpolator = vtkPeelImageInterpolator::Interpolator<std::vector<double>>;
using vtkPeelImageInterpolator::FeatureDistance;

/// One component of the input's scalars as double (the interpolator's
/// values), and the range of its finite values (empty: lo > hi).
inline void ReadComponent(
  vtkDataArray* scalars, int component, std::vector<double>& values, double range[2])
{
  const vtkIdType count = scalars->GetNumberOfTuples();
  values.resize(count);
  range[0] = VTK_DOUBLE_MAX;
  range[1] = -VTK_DOUBLE_MAX;
  for (vtkIdType id = 0; id < count; ++id)
  {
    const double v = scalars->GetComponent(id, component);
    values[id] = v;
    if (std::isfinite(v))
    {
      range[0] = std::min(range[0], v);
      range[1] = std::max(range[1], v);
    }
  }
}

/// A binary mask on the input's grid, read at the nearest point (as the
/// ray caster reads its mask texture): whether a value read at p passes.
struct BinaryMask
{
  std::vector<unsigned char> Pass; // 1 where the mask is > 0
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  glm::dvec3 Origin = glm::dvec3(0.0);
  glm::dvec3 Spacing = glm::dvec3(1.0);

  bool operator()(const glm::dvec3& p) const
  {
    const glm::dvec3 g = (p - this->Origin) / this->Spacing;
    std::size_t id = 0, stride = 1;
    for (int axis = 0; axis < 3; ++axis)
    {
      const int lo = this->Extent[2 * axis], hi = this->Extent[2 * axis + 1];
      const int i = std::min(std::max(static_cast<int>(std::floor(g[axis] + 0.5)), lo), hi);
      id += stride * static_cast<std::size_t>(i - lo);
      stride *= static_cast<std::size_t>(hi - lo + 1);
    }
    return this->Pass[id] != 0;
  }
};

/// The binary mask's pass values into mask, from a mask image that must lie
/// on the input's grid (whole: the input's whole extent); the problem, if it
/// cannot be used.
inline std::string ReadBinaryMask(
  vtkImageData* image, const int whole[6], vtkImageData* input, BinaryMask& mask)
{
  vtkDataArray* values = image->GetPointData()->GetScalars();
  if (!values || values->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return "it has no point scalars";
  }
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (image->GetExtent()[2 * axis] != whole[2 * axis] ||
      image->GetExtent()[2 * axis + 1] != whole[2 * axis + 1] ||
      std::abs(o[axis] - input->GetOrigin()[axis]) > 1e-6 * std::abs(s[axis]) ||
      std::abs(s[axis] - input->GetSpacing()[axis]) > 1e-6 * std::abs(s[axis]))
    {
      return "it is not on the input's grid (its extent, origin and spacing must be the input's)";
    }
  }
  mask.Pass.resize(static_cast<std::size_t>(values->GetNumberOfTuples()));
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    mask.Pass[id] = values->GetComponent(id, 0) > 0.0 ? 1 : 0;
  }
  image->GetExtent(mask.Extent);
  mask.Origin = glm::dvec3(o[0], o[1], o[2]);
  mask.Spacing = glm::dvec3(s[0], s[1], s[2]);
  return std::string();
}

/// The volume as the sampling rules read it: f(p), and empty where the
/// binary mask (if any) masks p out.
struct MaskedVolume
{
  const VolumeInterpolator* Volume = nullptr;
  const BinaryMask* Mask = nullptr;
  bool operator()(const glm::dvec3& p, double& value) const
  {
    return (*this->Volume)(p, value) && (!this->Mask || (*this->Mask)(p));
  }
};

/// Every component of the input (two to four), each read as the one
/// component is, with the binary mask; for the sampling rules the value
/// at p is whether its tuple shows (1 or 0), and the tuple itself is read
/// where the rules' descent ended.
struct ComponentVolume
{
  std::vector<VolumeInterpolator> Components;
  const BinaryMask* Mask = nullptr;
  vtkPeelComponentRule Visible;

  /// Every component at p into tuple; false outside the volume (tuple
  /// untouched).
  bool Read(const glm::dvec3& p, double* tuple) const
  {
    for (std::size_t c = 0; c < this->Components.size(); ++c)
    {
      if (!this->Components[c](p, tuple[c]))
      {
        return false;
      }
    }
    return true;
  }
  bool operator()(const glm::dvec3& p, double& shows) const
  {
    double tuple[4];
    if (!this->Read(p, tuple) || (this->Mask && !(*this->Mask)(p)))
    {
      return false;
    }
    shows = this->Visible(tuple) ? 1.0 : 0.0;
    return true;
  }
};

/// Every component of scalars as the worker reads them (one: into volume;
/// several: into multiple, whose interpolators take volume's geometry), and
/// each component's empty value (NaN: the component's minimum).
inline void ReadVolumes(vtkDataArray* scalars, double emptyValue, VolumeInterpolator& volume,
  ComponentVolume& multiple, double empty[4])
{
  const int components = scalars->GetNumberOfComponents();
  multiple.Components.assign(components > 1 ? components : 0, volume);
  multiple.Visible.Count = components;
  std::fill(empty, empty + 4, 0.0);
  for (int c = 0; c < components; ++c)
  {
    double range[2];
    VolumeInterpolator& read = components > 1 ? multiple.Components[c] : volume;
    ReadComponent(scalars, c, read.Data, range);
    empty[c] = std::isnan(emptyValue) ? (range[0] <= range[1] ? range[0] : 0.0) : emptyValue;
  }
}

struct OutputWorker
{
  MaskedVolume Volume;
  // Several components (null: one): the sampling rules read whether a
  // tuple shows, and every component is written from where the sample's
  // value comes from, EmptyValues where it is empty.
  const ComponentVolume* Components = nullptr;
  double EmptyValues[4] = { 0.0, 0.0, 0.0, 0.0 };
  vtkPiecewiseFunction* Opacity;
  std::vector<vtkPeelMath::PeelStage> Stages;
  double EmptyValue;
  bool SmoothRegions;
  glm::dvec3 Origin;
  glm::dvec3 Spacing;
  float* Out;
  // The material mask (GenerateMaterialMask): 1 material, 0 empty; null
  // when not generated.
  unsigned char* Mask = nullptr;
  int Extent[6];
  const FeatureDistance* Feature = nullptr;

  /// f'(p) by the sampling rules over volume (empty: emptyValue).
  template <typename Volume, typename Visible>
  double Sample(const glm::dvec3& p, const Volume& volume, const Visible& visible,
    double emptyValue, vtkPeelMath::SampleSource& source, vtkPeelMath::SampleTrace* trace) const
  {
    const int count = static_cast<int>(this->Stages.size());
    double value = emptyValue;
    source = vtkPeelMath::SampleSource::Direct;
    if (count > 0 && this->Feature)
    {
      return vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, emptyValue, volume,
        visible, &source, this->SmoothRegions, *this->Feature, trace);
    }
    if (count > 0)
    {
      return vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, emptyValue, volume,
        visible, &source, this->SmoothRegions, vtkPeelMath::NoFeature(), trace);
    }
    if (!volume(p, value))
    {
      source = vtkPeelMath::SampleSource::Empty;
      return emptyValue;
    }
    return value;
  }

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    const int stride = this->Components ? static_cast<int>(this->Components->Components.size()) : 1;
    auto visible = [this](double v) { return !this->Opacity || this->Opacity->GetValue(v) > 0.0; };
    auto shows = [](double v) { return v > 0.0; };
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const int j = this->Extent[2] + static_cast<int>(row % ny);
      const int k = this->Extent[4] + static_cast<int>(row / ny);
      float* out = this->Out + row * nx * stride;
      unsigned char* mask = this->Mask ? this->Mask + row * nx : nullptr;
      for (int i = this->Extent[0]; i <= this->Extent[1]; ++i, out += stride)
      {
        const glm::dvec3 p = this->Origin + glm::dvec3(i, j, k) * this->Spacing;
        vtkPeelMath::SampleSource source;
        // Where the value was read (asked for with a binary mask, and for
        // the components read there).
        vtkPeelMath::SampleTrace trace;
        trace.Position = p;
        const BinaryMask* binary = this->Components ? this->Components->Mask : this->Volume.Mask;
        vtkPeelMath::SampleTrace* traced = (binary || this->Components) ? &trace : nullptr;
        double tuple[4] = { this->EmptyValue, 0.0, 0.0, 0.0 };
        if (this->Components)
        {
          this->Sample(p, *this->Components, shows, 0.0, source, traced);
          std::copy(this->EmptyValues, this->EmptyValues + 4, tuple);
        }
        else
        {
          tuple[0] = this->Sample(p, this->Volume, visible, this->EmptyValue, source, traced);
        }
        // Material that the binary mask hides keeps its value, as the ray
        // caster's masked samples keep theirs for their neighbours'
        // gradients; only the material mask leaves it out.
        const bool hidden =
          source == vtkPeelMath::SampleSource::Empty && binary && !(*binary)(trace.Position);
        if (this->Components && (source != vtkPeelMath::SampleSource::Empty || hidden))
        {
          double read[4];
          if (this->Components->Read(trace.Position, read))
          {
            std::copy(read, read + stride, tuple);
          }
        }
        else if (hidden)
        {
          (*this->Volume.Volume)(trace.Position, tuple[0]);
        }
        for (int c = 0; c < stride; ++c)
        {
          out[c] = static_cast<float>(tuple[c]);
        }
        if (mask)
        {
          *mask++ = source == vtkPeelMath::SampleSource::Empty ? 0 : 1;
        }
      }
    }
  }
};
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelDeformWorker.h
