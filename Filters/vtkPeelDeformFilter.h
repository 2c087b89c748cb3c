/**
 * @class   vtkPeelDeformFilter
 * @brief   applies a peel to a volume in object space, on the CPU
 *
 * vtkPeelDeformFilter resamples its input volume through the template of a
 * vtkPeel with exactly the rules of the GPU mapper (docs/DESIGN.md §3.3): for each
 * output point p, u' = M^-1 p; outside the template box or in region 0 the
 * output is f(p); region 2 (the cut) is empty; region 1 reads the source
 * p_s = M(u' + D); region 3 reads p_s where the scalar opacity function gives
 * it opacity (all of it when no function is set) and f(p) elsewhere. f is the
 * trilinear interpolation of the input's scalars, every component (one to
 * four) read at the same source; f outside the input is empty. Empty
 * points get the EmptyValue.
 *
 * The output lies on the input's lattice (same origin and spacing, or a
 * finer one with Subdivision) with an extent grown to hold the template box, so flap material
 * rotated outside the input's bounds is kept. The box is held only as far as the flap can carry
 * the input's material into it (vtkPeel::GetPeeledBounds), so the output grows with the box only
 * up to that reach, however large the box; MaximumNumberOfPoints bounds it. The output scalars
 * are float, named like the input's, with its number of components; dependent components (colour
 * data, IndependentComponentsOff) keep the input's type, rounded, as VTK's ray caster draws
 * colour by its type (float RGBA is drawn white). The matrix used is the peel's
 * current one (GetTemplateMatrix): the last view-dependent matrix, or the fixed matrix.
 *
 * With several peels (AddPeel) each applies to what the earlier ones left,
 * the rules of vtkPeelMath::SamplePeeledStack and of the mapper.
 *
 * This is the reference for the GPU mapper's image tests and the path for
 * ParaView and distributed rendering. It is threaded with vtkSMPTools.
 *
 * @sa
 * vtkPeel vtkPeelStack vtkPeelVolumeMapper vtkPeelTemplateSource vtkPeelFeatureField
 */

#ifndef vtkPeelDeformFilter_h
#define vtkPeelDeformFilter_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkPeelFeatureField.h" // For vtkPeelFeatureField::AlignmentModes
#include "vtkSmartPointer.h"     // For the opacity functions

class vtkPeel;
class vtkPeelStack;
class vtkPiecewiseFunction;

class PEELAWAYFILTERS_EXPORT vtkPeelDeformFilter : public vtkImageAlgorithm
{
public:
  static vtkPeelDeformFilter* New();
  vtkTypeMacro(vtkPeelDeformFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The peels to apply, in order: each applies to the volume as the peels
   * added before it left it (vtkPeelStack), as vtkPeelVolumeMapper applies
   * them. Without a peel the input is passed through unchanged (resampled
   * to float). The filter has a stack of its own; SetPeels shares another
   * one (with a vtkPeelVolumeMapper, a vtkPeelRepresentation; null gives the
   * filter a new empty stack), and GetPeels is never null. The filter's
   * modification time follows the stack's.
   */
  void SetPeels(vtkPeelStack* peels);
  vtkPeelStack* GetPeels() { return this->Peels; }
  ///@}

  ///@{
  /**
   * Conveniences that edit GetPeels() (see vtkPeelStack): SetPeel makes a
   * peel the only one (null: none); GetPeel() is the first. AddPeel refuses
   * a null peel, one already applied and more than
   * vtkPeelStack::GetMaximumNumberOfPeels(), with an error.
   */
  void SetPeel(vtkPeel* peel);
  vtkPeel* GetPeel() { return this->GetPeel(0); }
  vtkPeel* GetPeel(int i);
  bool AddPeel(vtkPeel* peel);
  void RemovePeel(vtkPeel* peel);
  void RemoveAllPeels();
  int GetNumberOfPeels();
  ///@}

  ///@{
  /**
   * Value written where the peel leaves empty space and outside the input.
   * NaN (the default) means the minimum of the input's scalar range, which
   * needs the whole input; with a value set the filter streams (see
   * RequestUpdateExtent).
   */
  vtkSetMacro(EmptyValue, double);
  vtkGetMacro(EmptyValue, double);
  ///@}

  ///@{
  /**
   * Whether the output also carries a material mask: an unsigned char point
   * array named MaterialMaskArrayName (default "vtkPeelMaterialMask", as
   * vtkProbeFilter's vtkValidPointMask), 1 where the output holds the
   * input's material (untouched or displaced) and 0 where it is empty (the
   * cut, the vacated region, outside the input). The scalars stay the
   * active ones. Modes that must leave empty space out, rather than read the
   * EmptyValue there (a minimum or average intensity projection of the
   * output), give it to the stock ray caster as its mask input
   * (vtkGPUVolumeRayCastMapper::SetMaskInput with SetMaskTypeToBinary,
   * after vtkAssignAttribute makes it the scalars). VTK 9.1's and 9.2's ray
   * casters misplace a mask whose extent does not start at 0, and the
   * output's extent starts where the input's does and grows below it with
   * the template box: give the mapper copies of the output and the mask
   * whose extents start at 0, the origin moved to keep every point in place.
   * Default off.
   */
  vtkSetMacro(GenerateMaterialMask, bool);
  vtkGetMacro(GenerateMaterialMask, bool);
  vtkBooleanMacro(GenerateMaterialMask, bool);
  vtkSetStringMacro(MaterialMaskArrayName);
  vtkGetStringMacro(MaterialMaskArrayName);
  ///@}

  ///@{
  /**
   * Optional scalar opacity function that decides region 3: the flap wins
   * where it gives the displaced value opacity > 0. Default none (the flap
   * always wins). With several components, one function per component
   * (SetScalarOpacity(f) is component 0's, as vtkVolumeProperty's).
   */
  void SetScalarOpacity(vtkPiecewiseFunction* opacity) { this->SetScalarOpacity(0, opacity); }
  vtkPiecewiseFunction* GetScalarOpacity() { return this->GetScalarOpacity(0); }
  virtual void SetScalarOpacity(int component, vtkPiecewiseFunction* opacity);
  vtkPiecewiseFunction* GetScalarOpacity(int component);
  ///@}

  ///@{
  /**
   * How region 3 reads scalars of two to four components, as the volume
   * property that draws them does (vtkVolumeProperty's settings of the
   * same names): independent components (the default) show where one with
   * a weight above 0 has opacity by its own function; dependent ones (2:
   * luminance and alpha, 4: RGBA) where component 0's function gives the
   * last component opacity. Every component is deformed, read where the
   * sample's value comes from. Weights default to 1, clamped to [0, 1].
   */
  vtkSetMacro(IndependentComponents, vtkTypeBool);
  vtkGetMacro(IndependentComponents, vtkTypeBool);
  vtkBooleanMacro(IndependentComponents, vtkTypeBool);
  void SetComponentWeight(int component, double weight);
  double GetComponentWeight(int component);
  ///@}

  ///@{
  /**
   * Points of the output per input voxel edge: the output spacing is the
   * input's divided by this, on the same origin. Finer outputs approach the
   * GPU's per-sample evaluation (cut surfaces need not fall on input voxels).
   * Default 1; clamped to [1, 8].
   */
  vtkSetClampMacro(Subdivision, int, 1, 8);
  vtkGetMacro(Subdivision, int);
  ///@}

  ///@{
  /**
   * Decide the regions from the interpolated source position instead of the
   * template's nearest grid point, as vtkPeelVolumeMapper's SmoothRegions.
   * Default on, as there; off gives the thesis's binary mask.
   */
  vtkSetMacro(SmoothRegions, bool);
  vtkGetMacro(SmoothRegions, bool);
  vtkBooleanMacro(SmoothRegions, bool);
  ///@}

  ///@{
  /**
   * The most points the output may have, Subdivision and the template
   * boxes' growth together (an output of no more points than the input's
   * own is always allowed). A larger output is refused before anything is
   * allocated, with an error that names the sizes, and there is no output.
   * Default 2^28 (1 GiB of float: a 645^3 output); clamped to
   * [1, VTK_ID_MAX]. An allocation that fails within the limit is an error
   * too, with an empty output.
   */
  vtkSetClampMacro(MaximumNumberOfPoints, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * The view for pipelines without a camera (ParaView, batch runs): when it
   * is not zero, the filter orients a ViewDependent peel for this view
   * vector (from the surface point toward the eye, data space) before it
   * runs, as vtkPeelVolumeMapper does for its camera. Default (0, 0, 0):
   * the peel's current matrix is used as it is.
   */
  vtkSetVector3Macro(ViewVector, double);
  vtkGetVector3Macro(ViewVector, double);
  ///@}

  ///@{
  /**
   * How the peel meets the feature of interest
   * (vtkPeelFeatureField::AlignmentModes). Axis (the default): the
   * template's regions alone decide. Feature: the peel is aligned with the
   * feature (thesis Eq. 3.5, as vtkPeelVolumeMapper's): points inside the
   * feature are never displaced, and displaced points whose source lies in
   * it are empty, so the cut follows the feature's surface. Needs a usable
   * feature mask; otherwise RequestData fails with an error that names the
   * problem.
   */
  vtkSetClampMacro(Alignment, int, vtkPeelFeatureField::Axis, vtkPeelFeatureField::Feature);
  vtkGetMacro(Alignment, int);
  void SetAlignmentToAxis() { this->SetAlignment(vtkPeelFeatureField::Axis); }
  void SetAlignmentToFeature() { this->SetAlignment(vtkPeelFeatureField::Feature); }
  const char* GetAlignmentAsString()
  {
    return vtkPeelFeatureField::GetAlignmentAsString(this->Alignment);
  }
  ///@}

  ///@{
  /**
   * The feature of interest for Feature alignment: a label image on the
   * input's grid (see vtkPeelFeatureField) and its label (default 1). The
   * mask is never modified. It can also come through the pipeline, on the
   * optional input port 1 (SetFeatureMaskConnection; it then takes the place
   * of a mask set here, and is asked for whole).
   */
  void SetFeatureMaskConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetFeatureMask(vtkImageData* mask);
  vtkImageData* GetFeatureMask();
  void SetFeatureLabel(int label);
  int GetFeatureLabel();
  ///@}

  ///@{
  /**
   * A binary mask on the input's grid (the same extent, origin and spacing),
   * as vtkGPUVolumeRayCastMapper's binary mask input, read where each output
   * point's value comes from (its nearest point), as vtkPeelVolumeMapper
   * reads the same mask: masked material takes no part in the peel's
   * decisions (a region-3 flap whose source is masked shows what lies
   * below), and a point whose value comes from masked material is 0 in the
   * material mask (GenerateMaterialMask) but keeps its value, as the ray
   * caster's masked samples keep theirs for their neighbours' gradients.
   * The output drawn with its material mask as the stock mapper's binary
   * mask then matches the peel mapper with this mask. Optional input port
   * 2, read whole, never modified; a mask on another grid is an error.
   */
  void SetBinaryMaskData(vtkImageData* mask);
  void SetBinaryMaskConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  vtkImageData* GetBinaryMask();
  ///@}

  /// The modification time includes the peels, their matrices, the opacity
  /// and the feature mask.
  vtkMTimeType GetMTime() override;

protected:
  vtkPeelDeformFilter();
  ~vtkPeelDeformFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /**
   * Asks only for the input that the requested output piece reads: its own
   * points and, inside each template box, their sources through the peels
   * (the pre-image of the piece), grown by one voxel for the interpolation.
   * So the filter works piece by piece, and in parallel, without the whole
   * volume. Without a peel, or with the default EmptyValue (NaN: the input's
   * minimum), it asks for the whole input.
   */
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPeelStack* Peels;
  vtkSmartPointer<vtkPiecewiseFunction> ScalarOpacities[4];
  vtkTypeBool IndependentComponents = 1;
  double ComponentWeights[4] = { 1.0, 1.0, 1.0, 1.0 };
  double EmptyValue;
  int Subdivision;
  bool SmoothRegions;
  vtkIdType MaximumNumberOfPoints;
  int Alignment;
  vtkPeelFeatureField* FeatureField;
  double ViewVector[3];
  bool GenerateMaterialMask = false;
  char* MaterialMaskArrayName = nullptr;

private:
  vtkPeelDeformFilter(const vtkPeelDeformFilter&) = delete;
  void operator=(const vtkPeelDeformFilter&) = delete;

  /// RequestData's work; RequestData reports its allocation failures.
  int Deform(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  /// Whether component is 0 to 3 (an error if not).
  bool IsComponent(int component);

  unsigned long PeelsObserver = 0;
};

#endif
