/**
 * @file vtkPeelInputCheck.h
 * @brief what vtkPeelVolumeMapper checks of its input and volume property
 * before it peels
 *
 * Each function returns why the peel cannot render ("" when it can), in
 * words for the mapper's warning. Private to vtkPeelVolumeMapper.
 */

#ifndef vtkPeelInputCheck_h
#define vtkPeelInputCheck_h

#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkVolumeProperty;

namespace vtkPeelInputCheck
{
/// The input must be a vtkImageData volume (at least two points along
/// every axis, positive finite spacing) with single-component scalars.
std::string InputProblem(vtkDataSet* input, vtkDataArray* scalars);

/// The scalars must hold one value per point (cellFlag: per cell) of the
/// input; the message says how many they hold, and that nothing is drawn.
std::string ScalarCountProblem(vtkDataSet* input, vtkDataArray* scalars, bool cellFlag);

/// The property must use 1D transfer functions and no gradient opacity.
std::string PropertyProblem(vtkVolumeProperty* property);
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelInputCheck.h
