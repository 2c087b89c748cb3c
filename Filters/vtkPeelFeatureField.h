/**
 * @class   vtkPeelFeatureField
 * @brief   a segmented feature of interest as a signed distance field
 *
 * vtkPeelFeatureField holds a feature of interest, a label image and one
 * label, for feature-aligned peels (thesis Eq. 3.5, docs/DESIGN.md §3.3.5): samples
 * inside the feature are never displaced, and displaced samples whose
 * source lies inside it are empty. vtkPeelVolumeMapper and
 * vtkPeelDeformFilter both read the feature through this class, so that the
 * GPU and the CPU agree on where it is.
 *
 * The feature is represented by the signed Chebyshev (max-norm) distance of
 * each voxel to the nearest voxel of the other class, in voxels, shifted by
 * half a voxel so that it changes sign half way between a feature voxel and
 * its neighbour: 0.5 - d inside, d - 0.5 outside, clamped to
 * +-(MaximumDistance - 0.5). Interpolated trilinearly it gives a feature
 * surface between voxels (no staircase); negative means inside. It changes
 * by at most one per voxel step along an axis, so its magnitude tells how
 * far a point is from the surface: the mapper's gradients skip the full
 * rule's differences away from it. The field is stored as unsigned char,
 * value v encoding v / 16 - 8 exactly at the voxels. Only the feature's
 * bounding box grown by MaximumDistance is computed (beyond it every voxel
 * is outside at the clamp), so a small feature in a large mask is cheap.
 *
 * The label image must be a single-component integer image on the volume's
 * grid (same dimensions, origin, spacing and direction); Check() says what
 * is wrong otherwise.
 *
 * The feature API of the classes that use it is named after it: their
 * SetFeatureMask / SetFeatureLabel set this class's Mask and Label, and
 * their Alignment takes this class's AlignmentModes.
 *
 * @sa
 * vtkPeelVolumeMapper vtkPeelDeformFilter vtkPeelFeaturePlacement
 */

#ifndef vtkPeelFeatureField_h
#define vtkPeelFeatureField_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string

class vtkImageData;

class PEELAWAYFILTERS_EXPORT vtkPeelFeatureField : public vtkObject
{
public:
  static vtkPeelFeatureField* New();
  vtkTypeMacro(vtkPeelFeatureField, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How a peel meets the feature (vtkPeelVolumeMapper::SetAlignment,
   * vtkPeelDeformFilter::SetAlignment). Axis: the template's regions alone
   * decide. Feature: the peel is aligned with the feature (thesis Eq. 3.5):
   * samples inside it are never displaced, and displaced samples whose
   * source lies in it are empty.
   */
  enum AlignmentModes
  {
    Axis = 0,
    Feature = 1
  };

  /// "Axis" or "Feature" (anything but Feature reads as Axis).
  static const char* GetAlignmentAsString(int alignment)
  {
    return alignment == Feature ? "Feature" : "Axis";
  }

  /// Distances are clamped at this many voxels.
  static constexpr int MaximumDistance = 6;

  ///@{
  /**
   * The label image (point scalars, one integer label per voxel of the
   * volume). Default none. It is never modified.
   */
  virtual void SetMask(vtkImageData* mask);
  vtkGetObjectMacro(Mask, vtkImageData);
  ///@}

  ///@{
  /**
   * The label of the feature. Default 1.
   */
  vtkSetMacro(Label, int);
  vtkGetMacro(Label, int);
  ///@}

  /**
   * What is wrong with the mask for a volume on the given grid, or an empty
   * string when it can be used: no mask, no scalars, more than one
   * component, non-integer labels, another grid (dimensions, origin,
   * spacing or direction), or no voxel of the label. A null volume checks
   * the mask alone.
   */
  std::string Check(vtkImageData* volume);

  /**
   * The encoded signed distance field on the mask's grid (unsigned char
   * point scalars "FeatureDistance"), recomputed when the mask or the label
   * changed; nullptr when Check(nullptr) fails.
   */
  vtkImageData* GetField();

  /// Number of voxels of the label in the mask (0 without a usable mask).
  vtkIdType GetNumberOfFeatureVoxels();

  /// The index extent of the label's voxels (empty, 0 -1 ..., without a
  /// usable mask).
  void GetFeatureExtent(int extent[6]);

  /// The signed distance (voxels) that an encoded field value stands for.
  static double Decode(double encoded) { return encoded / 16.0 - 8.0; }

  /// The modification time includes the mask's.
  vtkMTimeType GetMTime() override;

protected:
  vtkPeelFeatureField();
  ~vtkPeelFeatureField() override;

  vtkImageData* Mask;
  int Label;

private:
  vtkPeelFeatureField(const vtkPeelFeatureField&) = delete;
  void operator=(const vtkPeelFeatureField&) = delete;

  bool UpdateField();

  vtkSmartPointer<vtkImageData> Field;
  vtkMTimeType FieldTime = 0;
  vtkIdType FeatureVoxels = 0;
  int FeatureExtent[6] = { 0, -1, 0, -1, 0, -1 };
};

#endif
