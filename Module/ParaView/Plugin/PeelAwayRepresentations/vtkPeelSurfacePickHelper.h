/**
 * @class   vtkPeelSurfacePickHelper
 * @brief   Runs a Peel Volume surface pick where the data is, for a client
 *
 * vtkPeelSurfacePickHelper is the server side of a click on the render view
 * that places a peel: the client gives the Peel Volume representation and
 * the world-space ray under the cursor (its near and far points), Update
 * picks along it through vtkPeelVolumeRepresentation::PickSurface, and the
 * client reads the result back as information properties (SurfacePicked,
 * SurfacePoint, Normal) and sets them on its peel. It exists only on the
 * render server, where the representation's renderer and data are, as
 * ParaView's own PickingHelper does for surface meshes.
 *
 * @sa
 * vtkPeelVolumeRepresentation vtkPeelPicker vtkPeel
 */

#ifndef vtkPeelSurfacePickHelper_h
#define vtkPeelSurfacePickHelper_h

#include "PeelAwayRepresentationsModule.h" // For export macro
#include "vtkObject.h"
#include "vtkWeakPointer.h" // For vtkWeakPointer

class vtkPeelVolumeRepresentation;

class PEELAWAYREPRESENTATIONS_EXPORT vtkPeelSurfacePickHelper : public vtkObject
{
public:
  static vtkPeelSurfacePickHelper* New();
  vtkTypeMacro(vtkPeelSurfacePickHelper, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The representation picked (default none: Update picks nothing).
  void SetRepresentation(vtkPeelVolumeRepresentation* representation);
  vtkPeelVolumeRepresentation* GetRepresentation();
  ///@}

  ///@{
  /// The ray's near and far points in world coordinates (default the
  /// origin and (0, 0, 1)).
  vtkSetVector3Macro(NearPoint, double);
  vtkGetVector3Macro(NearPoint, double);
  vtkSetVector3Macro(FarPoint, double);
  vtkGetVector3Macro(FarPoint, double);
  ///@}

  /// Picks along the ray; the results below are the pick's.
  void Update();

  ///@{
  /// The last Update's result: 1 on a hit, else 0 (also before any), and
  /// on a hit the surface point and outward unit normal in the volume's
  /// data coordinates (left as they were on a miss).
  vtkGetMacro(SurfacePicked, int);
  vtkGetVector3Macro(SurfacePoint, double);
  vtkGetVector3Macro(Normal, double);
  ///@}

protected:
  vtkPeelSurfacePickHelper();
  ~vtkPeelSurfacePickHelper() override;

private:
  vtkPeelSurfacePickHelper(const vtkPeelSurfacePickHelper&) = delete;
  void operator=(const vtkPeelSurfacePickHelper&) = delete;

  vtkWeakPointer<vtkPeelVolumeRepresentation> Representation;
  double NearPoint[3] = { 0.0, 0.0, 0.0 };
  double FarPoint[3] = { 0.0, 0.0, 1.0 };
  int SurfacePicked = 0;
  double SurfacePoint[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 0.0, 0.0, 1.0 };
};

#endif
