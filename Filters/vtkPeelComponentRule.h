/**
 * @file vtkPeelComponentRule.h
 * @brief How opaque a tuple of several components is, as VTK's ray caster
 * composites it (private to PeelAway).
 *
 * Independent components each have an opacity function and a weight: a
 * tuple is as opaque as its most opaque component with a weight above 0
 * (those are the ones the ray caster composites). Dependent ones (LA,
 * RGBA) are as opaque as the first function makes their last component. A
 * component without a function is fully opaque. A region-3 flap value
 * shows where the tuple's opacity is above 0; the picker's first hit reads
 * the same opacity.
 */

#ifndef vtkPeelComponentRule_h
#define vtkPeelComponentRule_h

#include "vtkPiecewiseFunction.h"

#include <algorithm>

struct vtkPeelComponentRule
{
  int Count = 1;
  bool Independent = true;
  vtkPiecewiseFunction* Opacity[4] = { nullptr, nullptr, nullptr, nullptr };
  double Weight[4] = { 1.0, 1.0, 1.0, 1.0 };

  double OpacityOf(const double* tuple) const
  {
    if (!this->Independent)
    {
      return this->Opacity[0] ? this->Opacity[0]->GetValue(tuple[this->Count - 1]) : 1.0;
    }
    double most = 0.0;
    for (int c = 0; c < this->Count; ++c)
    {
      if (this->Weight[c] > 0.0)
      {
        most = std::max(most, this->Opacity[c] ? this->Opacity[c]->GetValue(tuple[c]) : 1.0);
      }
    }
    return most;
  }

  bool operator()(const double* tuple) const { return this->OpacityOf(tuple) > 0.0; }
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelComponentRule.h
