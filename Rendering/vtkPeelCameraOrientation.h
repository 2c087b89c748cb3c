/**
 * @class   vtkPeelCameraOrientation
 * @brief   orients peels for a renderer's camera
 *
 * vtkPeelCameraOrientation turns a renderer's active camera and a prop's
 * matrix into the vectors a vtkPeel is oriented by (docs/DESIGN.md §3.4): the unit view vector at
 * the peel's surface point and the camera's right vector, both in the volume's data space, then
 * updates the peel's template matrix with them. vtkPeelVolumeMapper orients its peels this way at
 * every render, and vtkPeelRepresentation does the same where its outline must follow the peel
 * in the same frame. Fixed peels keep their matrix. The math is in
 * vtkPeelCameraMath.h.
 *
 * @sa
 * vtkPeel vtkPeelVolumeMapper vtkPeelRepresentation
 */

#ifndef vtkPeelCameraOrientation_h
#define vtkPeelCameraOrientation_h

#include "PeelAwayRenderingModule.h" // For export macro
#include "vtkObject.h"

class vtkPeel;
class vtkProp3D;
class vtkRenderer;

class PEELAWAYRENDERING_EXPORT vtkPeelCameraOrientation : public vtkObject
{
public:
  static vtkPeelCameraOrientation* New();
  vtkTypeMacro(vtkPeelCameraOrientation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Orients a peel for the renderer's active camera and the prop's matrix.
   * Returns false, leaving the matrix as it was, where no usable matrix
   * results (or an argument is missing).
   */
  static bool OrientPeel(vtkPeel* peel, vtkRenderer* ren, vtkProp3D* prop);

  /**
   * The unit vector from surfacePoint (data space) toward the eye, in data
   * space; minus the direction of projection for a parallel camera or an
   * eye on the point. False where an argument is missing.
   */
  static bool ComputeViewVector(
    vtkRenderer* ren, vtkProp3D* prop, const double surfacePoint[3], double view[3]);

protected:
  vtkPeelCameraOrientation() = default;
  ~vtkPeelCameraOrientation() override = default;

private:
  vtkPeelCameraOrientation(const vtkPeelCameraOrientation&) = delete;
  void operator=(const vtkPeelCameraOrientation&) = delete;
};

#endif
