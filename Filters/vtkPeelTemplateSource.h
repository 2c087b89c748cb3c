/**
 * @class   vtkPeelTemplateSource
 * @brief   samples the inverse displacement and region mask of a peel
 *
 * vtkPeelTemplateSource is a source (no inputs) that samples the rigid peel
 * template of the view-dependent peel-away on a regular grid spanning
 * template space [-1, 1]^3: origin (-1, -1, -1), spacing 2 / (resolution - 1)
 * per axis, so that point coordinates are template coordinates.
 *
 * The output has one float point-data array named "PeelTemplate" with four
 * components: the displacement D = s - u' from a grid point u' to its source
 * s = R_phi^-1 u' (template units, written at every point so that trilinear
 * interpolation of D is exact) and the region A: 0 untouched, 1 flap, 2
 * vacated (the cut), 3 flap lying over untouched material. With
 * ThesisRegions on, region 3 is written as 1, as in the thesis.
 *
 * With TemplateType Curl the flap bends progressively from the hinge like
 * skin instead of turning as a rigid plate (vtkPeelMath::CurlFlap): D is
 * then the curl's closed-form inverse, smooth but not linear, so trilinear
 * interpolation of D is close rather than exact.
 *
 * The sampling is threaded with vtkSMPTools and honours the requested update
 * extent, so the source streams. The math lives in vtkPeelMath.h.
 *
 * @sa
 * vtkSampleFunction vtkPeelPhantomSource
 */

#ifndef vtkPeelTemplateSource_h
#define vtkPeelTemplateSource_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class PEELAWAYFILTERS_EXPORT vtkPeelTemplateSource : public vtkImageAlgorithm
{
public:
  static vtkPeelTemplateSource* New();
  vtkTypeMacro(vtkPeelTemplateSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of grid points per axis. Default 64 x 64 x 64; each axis is
   * clamped to [2, 512].
   */
  void SetResolution(int rx, int ry, int rz);
  void SetResolution(const int r[3]) { this->SetResolution(r[0], r[1], r[2]); }
  vtkGetVector3Macro(Resolution, int);
  ///@}

  ///@{
  /**
   * Peel angle phi in degrees: 0 leaves the volume untouched, 180 folds the
   * flap over. Default 90; clamped to [0, 180]. A NaN or infinite angle is
   * rejected with an error and the angle is kept.
   */
  void SetAngle(double degrees);
  vtkGetMacro(Angle, double);
  ///@}

  ///@{
  /**
   * When on, region 3 (flap over untouched material) is written as 1, which
   * is the thesis's Algorithm 1. Default off.
   */
  vtkSetMacro(ThesisRegions, bool);
  vtkGetMacro(ThesisRegions, bool);
  vtkBooleanMacro(ThesisRegions, bool);
  ///@}

  enum TemplateTypes
  {
    Rigid = 0,
    Curl = 1
  };

  ///@{
  /**
   * The flap's motion: Rigid (the default: the thesis's rotation about the
   * hinge) or Curl (the flap bends along its length, see vtkPeelMath.h).
   */
  vtkSetClampMacro(TemplateType, int, Rigid, Curl);
  vtkGetMacro(TemplateType, int);
  void SetTemplateTypeToRigid() { this->SetTemplateType(Rigid); }
  void SetTemplateTypeToCurl() { this->SetTemplateType(Curl); }
  const char* GetTemplateTypeAsString();
  ///@}

  ///@{
  /**
   * Curl only: the part of the angle by which the flap bends along its
   * length; the rest turns it about the hinge. 1 curls it all, from a flat
   * start at the hinge. Default 0.5, clamped to [0.05, 1]; NaN is rejected
   * with an error and the fraction is kept.
   */
  void SetCurlFraction(double fraction);
  vtkGetMacro(CurlFraction, double);
  ///@}

  /// Name of the output point-data array.
  static const char* GetTemplateArrayName() { return "PeelTemplate"; }

  /// Limits of the resolution per axis.
  static constexpr int MinimumResolution = 2;
  static constexpr int MaximumResolution = 512;

protected:
  vtkPeelTemplateSource();
  ~vtkPeelTemplateSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int Resolution[3];
  double Angle;
  bool ThesisRegions;
  int TemplateType;
  double CurlFraction;

private:
  vtkPeelTemplateSource(const vtkPeelTemplateSource&) = delete;
  void operator=(const vtkPeelTemplateSource&) = delete;
};

#endif
