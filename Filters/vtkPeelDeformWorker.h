// The per-row work of vtkPeelDeformFilter: f' (docs/DESIGN.md §3.3) at every
// output point of a row, for vtkSMPTools. Private to the filter.
#ifndef vtkPeelDeformWorker_h
#define vtkPeelDeformWorker_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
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

struct OutputWorker
{
  MaskedVolume Volume;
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

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    auto visible = [this](double v) { return !this->Opacity || this->Opacity->GetValue(v) > 0.0; };
    const int count = static_cast<int>(this->Stages.size());
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const int j = this->Extent[2] + static_cast<int>(row % ny);
      const int k = this->Extent[4] + static_cast<int>(row / ny);
      float* out = this->Out + row * nx;
      unsigned char* mask = this->Mask ? this->Mask + row * nx : nullptr;
      for (int i = this->Extent[0]; i <= this->Extent[1]; ++i, ++out)
      {
        const glm::dvec3 p = this->Origin + glm::dvec3(i, j, k) * this->Spacing;
        double value = this->EmptyValue;
        vtkPeelMath::SampleSource source = vtkPeelMath::SampleSource::Direct;
        // Where the value was read (asked for only with a binary mask).
        vtkPeelMath::SampleTrace trace;
        trace.Position = p;
        vtkPeelMath::SampleTrace* traced = this->Volume.Mask ? &trace : nullptr;
        if (count > 0 && this->Feature)
        {
          value = vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, this->EmptyValue,
            this->Volume, visible, &source, this->SmoothRegions, *this->Feature, traced);
        }
        else if (count > 0)
        {
          value = vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, this->EmptyValue,
            this->Volume, visible, &source, this->SmoothRegions, vtkPeelMath::NoFeature(), traced);
        }
        else if (!this->Volume(p, value))
        {
          value = this->EmptyValue;
          source = vtkPeelMath::SampleSource::Empty;
        }
        // Material that the binary mask hides keeps its value, as the ray
        // caster's masked samples keep theirs for their neighbours'
        // gradients; only the material mask leaves it out.
        double unmasked;
        if (source == vtkPeelMath::SampleSource::Empty && this->Volume.Mask &&
          !(*this->Volume.Mask)(trace.Position) && (*this->Volume.Volume)(trace.Position, unmasked))
        {
          value = unmasked;
        }
        *out = static_cast<float>(value);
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
