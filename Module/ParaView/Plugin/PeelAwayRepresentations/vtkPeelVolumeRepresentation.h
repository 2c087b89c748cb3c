/**
 * @class   vtkPeelVolumeRepresentation
 * @brief   ParaView's volume representation of image data, drawn with the peel
 *
 * vtkPeelVolumeRepresentation is ParaView's vtkImageVolumeRepresentation
 * with vtkPeelVolumeMapper in place of its volume mapper: the view-dependent
 * peel, oriented for the render view's camera on every render, on the
 * volume's own colour and opacity functions. It is the "Peel Volume"
 * representation of image data in ParaView. The peel (vtkPeel: placement,
 * size, depth, angle, orientation mode) is set with SetPeel, further peels,
 * each applied to what the ones before it show (vtkPeelStack), with
 * AddMorePeel; the mapper's
 * own settings (whether the peel is drawn, the sampling mode, smooth
 * regions, feature alignment with the feature mask on the second input
 * port) are forwarded. The bounds the representation reports to the
 * view hold the flap from every view (vtkPeel::GetViewIndependentPeeledBounds),
 * so that resetting the camera and its clipping range keep it in sight.
 *
 * PickSurface picks the rendered surface along a ray, where the data is
 * (vtkPeelSurfacePickHelper runs it on the server for a client, which
 * holds no data), for a click on the view to place a peel.
 *
 * The peel needs the whole flap's material on the rank that draws it: with
 * the volume split over several ranks, the representation says so once and
 * draws the volume without the peel (the Peel Deform filter, which streams,
 * is the distributed path).
 *
 * @sa
 * vtkPeelVolumeMapper vtkPeel vtkImageVolumeRepresentation vtkPeelSurfacePickHelper
 */

#ifndef vtkPeelVolumeRepresentation_h
#define vtkPeelVolumeRepresentation_h

#include "PeelAwayRepresentationsModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkWeakPointer.h"  // For vtkWeakPointer

#include <vector> // For std::vector

class vtkImageData;
class vtkPeel;
class vtkPeelVolumeMapper;

class PEELAWAYREPRESENTATIONS_EXPORT vtkPeelVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkPeelVolumeRepresentation* New();
  vtkTypeMacro(vtkPeelVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The peel drawn (default: none, the plain volume).
   */
  void SetPeel(vtkPeel* peel);
  vtkPeel* GetPeel();
  ///@}

  ///@{
  /**
   * Peels after the first, in order (at most vtkPeelStack's limit in all).
   */
  void AddMorePeel(vtkPeel* peel);
  void RemoveAllMorePeels();
  ///@}

  ///@{
  /// vtkPeelVolumeMapper's settings: whether the peel is drawn (default on),
  /// the sampling mode (default Template), smooth regions (default on), and
  /// for feature-aligned peels the alignment (default Axis) and the
  /// feature's label (default 1) in the feature mask, the image on the
  /// representation's second input port (optional; a label image on the
  /// volume's grid, never modified).
  void SetPeelEnabled(bool enabled);
  void SetSamplingMode(int mode);
  void SetSmoothRegions(bool smooth);
  void SetAlignment(int alignment);
  void SetFeatureLabel(int label);
  ///@}

  /**
   * Picks the first visible surface of the volume along the world-space
   * segment from nearPoint to farPoint (a display position's near and far
   * points), with vtkPeelPicker in the renderer of the view the
   * representation is shown in, through the peels as they were last drawn.
   * Returns whether it hit; point and normal are then the surface point and
   * outward unit normal in the volume's data coordinates, as vtkPeel takes
   * them. With several ranks nothing is picked (no rank holds the whole
   * volume), said once.
   */
  bool PickSurface(
    const double nearPoint[3], const double farPoint[3], double point[3], double normal[3]);

  /// The mapper that draws the volume.
  vtkPeelVolumeMapper* GetPeelMapper();

  /// As the superclass's; the bounds given to the view hold the flap.
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

protected:
  vtkPeelVolumeRepresentation();
  ~vtkPeelVolumeRepresentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

private:
  vtkPeelVolumeRepresentation(const vtkPeelVolumeRepresentation&) = delete;
  void operator=(const vtkPeelVolumeRepresentation&) = delete;

  /// Puts the peels in the mapper's stack: the first, then the others.
  void UpdatePeels();

  vtkSmartPointer<vtkPeel> FirstPeel;
  std::vector<vtkSmartPointer<vtkPeel>> MorePeels;
  bool PeelEnabled = true;
  bool Distributed = false;
  bool DistributedSaid = false;
  bool DistributedPickSaid = false;
  vtkSmartPointer<vtkImageData> FeatureMask;
  vtkWeakPointer<vtkImageData> FeatureMaskSource;
  vtkMTimeType FeatureMaskTime = 0;
};

#endif
