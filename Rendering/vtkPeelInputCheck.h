/**
 * @file vtkPeelInputCheck.h
 * @brief what vtkPeelVolumeMapper checks of its input and volume property
 * before it peels
 *
 * Each function returns why the peel cannot render ("" when it can), in
 * words for the mapper's warning, or (DrawProblem) why nothing can be
 * drawn at all. Private to vtkPeelVolumeMapper.
 */

#ifndef vtkPeelInputCheck_h
#define vtkPeelInputCheck_h

#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkGPUVolumeRayCastMapper;
class vtkPeelVolumeMapper;
class vtkRenderer;
class vtkVolume;
class vtkVolumeMapper;
class vtkVolumeProperty;

namespace vtkPeelInputCheck
{
/// The input must be a vtkImageData volume (at least two points along
/// every axis, positive finite spacing) with scalars.
std::string InputProblem(vtkDataSet* input, vtkDataArray* scalars);

/// A setting that cannot mean anything with this input, for an error (the
/// stock image is drawn): a 2D transfer function on dependent components.
std::string PeelInputError(vtkVolumeMapper* mapper, vtkVolume* vol);

/// The scalars must hold one value per point (cellFlag: per cell) of the
/// input; the message says how many they hold, and that nothing is drawn.
std::string ScalarCountProblem(vtkDataSet* input, vtkDataArray* scalars, bool cellFlag);

/// The property must use 1D transfer functions or a 2D table that
/// vtkPeelTransferFunction2D::Check accepts.
std::string PropertyProblem(vtkVolumeProperty* property);

/// Why the peel cannot render this volume (the first problem found): the
/// input, partitions, a label-map mask, the depth pass and render-to-image
/// modes, the property, a flap transfer function with several components.
std::string PeelProblem(vtkPeelVolumeMapper* mapper, vtkVolume* vol);

/// Why VTK's ray caster cannot draw the mapper's input at all, after
/// updating it: no input, and the problems its own checks report on every
/// frame (no scalars, field scalars, an unsupported type or number of
/// components, a scalar count that does not match the image, cell scalars
/// on a 2D image, which give no 3D texture), a singular direction matrix
/// (which places the image nowhere: the ray caster draws nothing, silently),
/// and a 2D image seen exactly along its flat axis by a parallel camera, a
/// frame the ray caster never finishes.
std::string DrawProblem(vtkVolumeMapper* mapper, vtkRenderer* ren, vtkVolume* vol);
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelInputCheck.h
