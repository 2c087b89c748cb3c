/**
 * @class   vtkPeelPhantomSource
 * @brief   procedural layered phantom with a labelled inner feature
 *
 * vtkPeelPhantomSource produces the embedded default data of PeelAway: a
 * volume of concentric ellipsoidal layers (skin, fat, muscle, a bone-like
 * shell and soft interior) around an inner ellipsoidal feature, on a chosen
 * grid and spacing. Every surface is an exact level set of the normalised
 * radius r(p) = |(p - c) / a| (a = semi-axes), so tests know the exact
 * position and normal of each surface: the outer surface is r = 1 and its
 * outward normal is normalize((p - c) / a^2).
 *
 * Output port 0 is the density volume (unsigned char, array "Density"): each
 * layer boundary is a smooth step of width SmoothWidth (physical units)
 * centred on the exact surface, so the 50% crossing lies on it wherever the
 * layer is thicker than the step (the skin is 6% of the semi-axis). Output port
 * 1 is the matching label image (unsigned char, array "Labels"): the label of
 * the region containing each voxel centre (see the Label enumeration).
 *
 * The volume is centred in its bounding box; semi-axes are given relative to
 * the box's half size, so anisotropic spacing keeps the phantom inside.
 *
 * @sa
 * vtkPeelTemplateSource vtkImageEllipsoidSource
 */

#ifndef vtkPeelPhantomSource_h
#define vtkPeelPhantomSource_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class PEELAWAYFILTERS_EXPORT vtkPeelPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkPeelPhantomSource* New();
  vtkTypeMacro(vtkPeelPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Labels written to output port 1.
  enum Label
  {
    Background = 0,
    Skin = 1,
    Fat = 2,
    Muscle = 3,
    Bone = 4,
    Interior = 5,
    Feature = 6
  };

  ///@{
  /**
   * Number of voxels per axis. Default 128 x 128 x 128; each axis is clamped
   * to [1, 4096].
   */
  void SetDimensions(int nx, int ny, int nz);
  void SetDimensions(const int d[3]) { this->SetDimensions(d[0], d[1], d[2]); }
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Voxel spacing. Default (1, 1, 1); every component must be positive and
   * finite (other values are rejected with an error).
   */
  void SetSpacing(double sx, double sy, double sz);
  void SetSpacing(const double s[3]) { this->SetSpacing(s[0], s[1], s[2]); }
  vtkGetVector3Macro(Spacing, double);
  ///@}

  ///@{
  /**
   * Origin of the volume (position of voxel 0). Default (0, 0, 0).
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * Semi-axes of the outer (skin) surface relative to the half size of the
   * volume's bounding box. Default (0.9, 0.8, 0.85); clamped to [0.01, 1].
   */
  void SetRelativeRadii(double rx, double ry, double rz);
  vtkGetVector3Macro(RelativeRadii, double);
  ///@}

  ///@{
  /**
   * Width (physical units) of the smooth step at each surface. 0 gives
   * binary layers. Default 1.5; clamped to [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(SmoothWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothWidth, double);
  ///@}

  /**
   * Exact geometry of the phantom for the current settings: centre and
   * semi-axes (physical units) of the outer surface.
   */
  void GetOuterEllipsoid(double center[3], double semiAxes[3]);

  /**
   * Outer boundary of each layer as a normalised radius: skin 1, fat, muscle,
   * bone, interior. The feature is an ellipsoid in normalised coordinates
   * with the centre and radius given by GetFeatureSphere.
   */
  static double GetLayerRadius(int label);
  static void GetFeatureSphere(double center[3], double* radius);

  /// Density written for each label (the plateau value inside the layer).
  static double GetLabelDensity(int label);

  /**
   * Exact density at a physical point (the value the output samples).
   */
  double EvaluateDensity(const double p[3]);

  /**
   * Exact label of a physical point.
   */
  int EvaluateLabel(const double p[3]);

  /// Output ports.
  vtkImageData* GetDensityOutput() { return this->GetOutput(0); }
  vtkImageData* GetLabelOutput() { return this->GetOutput(1); }

protected:
  vtkPeelPhantomSource();
  ~vtkPeelPhantomSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3];
  double Spacing[3];
  double Origin[3];
  double RelativeRadii[3];
  double SmoothWidth;

private:
  vtkPeelPhantomSource(const vtkPeelPhantomSource&) = delete;
  void operator=(const vtkPeelPhantomSource&) = delete;
};

#endif
