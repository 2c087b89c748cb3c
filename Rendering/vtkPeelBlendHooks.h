/**
 * @file vtkPeelBlendHooks.h
 * @brief the replacements in the ray caster's per-blend-mode body that
 * make each blend mode reduce, composite or slice the peeled field
 *
 * Composite blending's opacity and colour lookups, the reductions' tests
 * (maximum, minimum, average, additive), the isosurface's crossing state
 * and the slice's one sample go through the macros that
 * vtkPeelRayLoop.glsl defines for each copy of the loop body; the
 * functions behind them are in vtkPeelShading.glsl. Private to
 * vtkPeelShaderInjector, which installs them with its other replacements.
 */

#ifndef vtkPeelBlendHooks_h
#define vtkPeelBlendHooks_h

#include "vtkPeelShaderInjector.h" // For Configuration, Replacement

#include <vector> // For std::vector

namespace vtkPeelBlendHooks
{
/// Appends the blend mode's replacements for the configuration to r.
void Append(const vtkPeelShaderInjector::Configuration& c,
  std::vector<vtkPeelShaderInjector::Replacement>& r);
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelBlendHooks.h
