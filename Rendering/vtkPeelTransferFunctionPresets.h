/**
 * @class   vtkPeelTransferFunctionPresets
 * @brief   transfer functions for the phantom and for MRI head scans
 *
 * Static helpers that fill a vtkVolumeProperty with colour and opacity
 * transfer functions suited to PeelAway's data: the layered phantom of
 * vtkPeelPhantomSource (skin opaque enough to hide what is under it, so the
 * peel has something to reveal) and T1 MRI head scans such as Colin27,
 * stretched over a given scalar range. Examples, tests and benchmarks share
 * them so that they all render the same scene.
 *
 * @sa
 * vtkPeelPhantomSource vtkVolumeProperty
 */

#ifndef vtkPeelTransferFunctionPresets_h
#define vtkPeelTransferFunctionPresets_h

#include "PeelAwayRenderingModule.h" // For export macro
#include "vtkObject.h"

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

class PEELAWAYRENDERING_EXPORT vtkPeelTransferFunctionPresets : public vtkObject
{
public:
  static vtkPeelTransferFunctionPresets* New();
  vtkTypeMacro(vtkPeelTransferFunctionPresets, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Phantom preset (densities 0..255 of vtkPeelPhantomSource) on a volume
   * property: colour, scalar opacity, linear interpolation, shading on.
   */
  static void ApplyPhantom(vtkVolumeProperty* property);

  /// The phantom's colour and opacity functions alone.
  static void FillPhantom(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity);

  /**
   * The phantom preset as a 2D transfer function (scalar x gradient
   * magnitude, vtkVolumeProperty::SetTransferFunction2D) over the volume's
   * scalar range [range[0], range[1]], as the ray caster spans the table:
   * 256 columns, 64 rows over the normalised gradient magnitude [0, 1].
   * Homogeneous tissue keeps a sixth of its opacity and boundaries all of
   * it, brightened towards white. Also sets the property's transfer
   * function mode to 2D, linear interpolation and shading on.
   */
  static void ApplyPhantom2D(vtkVolumeProperty* property, const double range[2]);

  /**
   * A contrasting preset for material shown through the peel (thesis Fig.
   * 5.2): the flap in cool blue-green tones, same opacities.
   */
  static void FillPhantomPeeled(vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity);

  /**
   * T1 MRI preset (skin, grey and white matter) stretched over
   * [low, high] on a volume property.
   */
  static void ApplyMRI(vtkVolumeProperty* property, double low, double high);

protected:
  vtkPeelTransferFunctionPresets() = default;
  ~vtkPeelTransferFunctionPresets() override = default;

private:
  vtkPeelTransferFunctionPresets(const vtkPeelTransferFunctionPresets&) = delete;
  void operator=(const vtkPeelTransferFunctionPresets&) = delete;
};

#endif
