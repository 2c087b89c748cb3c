// The per-row work of vtkPeelDeformFilter: f' (docs/DESIGN.md §3.3) at every
// output point of a row, for vtkSMPTools. Private to the filter.
#ifndef vtkPeelDeformWorker_h
#define vtkPeelDeformWorker_h

#include "vtkDataArray.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelMath.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPiecewiseFunction.h"

#include <algorithm>
#include <cmath>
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

struct OutputWorker
{
  const VolumeInterpolator* Volume;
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
        if (count > 0 && this->Feature)
        {
          value = vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, this->EmptyValue,
            *this->Volume, visible, &source, this->SmoothRegions, *this->Feature);
        }
        else if (count > 0)
        {
          value = vtkPeelMath::SamplePeeledStack(p, this->Stages.data(), count, this->EmptyValue,
            *this->Volume, visible, &source, this->SmoothRegions);
        }
        else if (!(*this->Volume)(p, value))
        {
          value = this->EmptyValue;
          source = vtkPeelMath::SampleSource::Empty;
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
