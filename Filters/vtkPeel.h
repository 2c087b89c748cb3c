/**
 * @class   vtkPeel
 * @brief   one peel: its template, placement and orientation
 *
 * vtkPeel describes one view-dependent peel-away and is usable without
 * OpenGL. It owns a vtkPeelTemplateSource (regenerated when the angle or the
 * resolution changes) and computes the template matrix M, which maps
 * template space [-1, 1]^3 to the volume's data space: the input image's
 * physical coordinates, origin + direction * (index * spacing), as
 * vtkImageData::TransformIndexToPhysicalPoint gives them and
 * vtkPeelPicker::GetPickInDataCoordinates returns picks. The volume's prop
 * matrix (its UserMatrix included) takes data space to the world. For an
 * image with a direction matrix the surface point, normal, half extents and
 * a Fixed matrix are therefore given in its physical space, not along its
 * index axes.
 *
 * In ViewDependent mode (the default) M is computed for each view from the
 * surface point p0, the outward normal n, the depth d of the cut below the
 * surface and the half extents, so that the flap always bends away from the
 * viewer (docs/DESIGN.md §3.4): x = the view vector projected onto the surface,
 * z = n, centre p0 - d n. When the view runs along the normal the previous x
 * axis is kept. In Fixed mode M is the matrix given to SetTemplateMatrix.
 *
 * vtkPeelVolumeMapper calls UpdateTemplateMatrix with the camera's view
 * vector each render; GetTemplateMatrix returns the matrix of the last one.
 *
 * @sa
 * vtkPeelTemplateSource vtkPeelVolumeMapper vtkPeelDeformFilter
 */

#ifndef vtkPeel_h
#define vtkPeel_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkNew.h"                // For vtkNew
#include "vtkObject.h"

class vtkImageData;
class vtkMatrix4x4;
class vtkPeelTemplateSource;

class PEELAWAYFILTERS_EXPORT vtkPeel : public vtkObject
{
public:
  static vtkPeel* New();
  vtkTypeMacro(vtkPeel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OrientationModes
  {
    ViewDependent = 0,
    Fixed = 1,
    ScreenAligned = 2
  };

  ///@{
  /**
   * Peel angle in degrees, forwarded to the template source. Default 90;
   * clamped to [0, 180]; NaN and infinite angles are rejected with an error.
   */
  void SetAngle(double degrees);
  double GetAngle();
  ///@}

  ///@{
  /**
   * Resolution of the template grid. Default 64 x 64 x 64; clamped to
   * [2, 512] per axis.
   */
  void SetTemplateResolution(int rx, int ry, int rz);
  int* GetTemplateResolution() VTK_SIZEHINT(3);
  ///@}

  ///@{
  /**
   * Write region 3 as 1 (the thesis's regions). Default off.
   */
  void SetThesisRegions(bool thesis);
  bool GetThesisRegions();
  ///@}

  ///@{
  /**
   * The flap's motion, forwarded to the template source: Rigid (the
   * default) or Curl (the flap bends progressively from the hinge like
   * skin; vtkPeelTemplateSource), with the part of the angle it bends by
   * (CurlFraction, default 0.5, range [0.05, 1]). A curling peel needs the
   * template: vtkPeelVolumeMapper's Analytic mode renders it in Template
   * mode.
   */
  void SetTemplateType(int type);
  int GetTemplateType();
  void SetTemplateTypeToRigid() { this->SetTemplateType(0); }
  void SetTemplateTypeToCurl() { this->SetTemplateType(1); }
  void SetCurlFraction(double fraction);
  double GetCurlFraction();
  /// Whether the flap turns as a rigid plate (its source map is linear).
  bool IsRigid() { return this->GetTemplateType() == 0; }
  ///@}

  /**
   * The largest magnitude of a coordinate, half extent, depth or template
   * matrix entry a peel accepts (1e30): beyond it the shader's float
   * matrices cannot hold the peel on any volume.
   */
  static double GetMaximumCoordinate() { return 1e30; }

  ///@{
  /**
   * The clicked surface point p0 in data space. Default (0, 0, 0). Values
   * that are not finite or beyond GetMaximumCoordinate() are rejected with
   * an error.
   */
  void SetSurfacePoint(double x, double y, double z);
  void SetSurfacePoint(const double p[3]) { this->SetSurfacePoint(p[0], p[1], p[2]); }
  vtkGetVector3Macro(SurfacePoint, double);
  ///@}

  ///@{
  /**
   * Outward surface normal at p0 (data space); normalised when set. Default
   * (0, 0, 1). A zero or non-finite normal is rejected with an error;
   * finite normals of any length are accepted (scaled before they are
   * normalised).
   */
  void SetNormal(double x, double y, double z);
  void SetNormal(const double n[3]) { this->SetNormal(n[0], n[1], n[2]); }
  vtkGetVector3Macro(Normal, double);
  ///@}

  ///@{
  /**
   * Half extents (sx, sy, sz) of the template box in data units. Default
   * (10, 10, 10). Each must be positive and at most GetMaximumCoordinate();
   * others are rejected with an error. (Extents too small for a volume's
   * voxels are refused when it renders, once.)
   */
  void SetHalfExtents(double sx, double sy, double sz);
  void SetHalfExtents(const double s[3]) { this->SetHalfExtents(s[0], s[1], s[2]); }
  vtkGetVector3Macro(HalfExtents, double);
  ///@}

  ///@{
  /**
   * Depth of the cut plane below the surface point, data units. Default 5.
   * Must be finite and within +-GetMaximumCoordinate().
   */
  void SetDepth(double depth);
  vtkGetMacro(Depth, double);
  ///@}

  ///@{
  /**
   * How M is obtained: ViewDependent (the default: explore mode), Fixed (the
   * matrix given to SetTemplateMatrix) or ScreenAligned (presentation mode,
   * as vtkPeelFeaturePlacement sets it: z toward the eye, x the camera's
   * right, centre SurfacePoint - Depth z; the normal is not used).
   */
  vtkSetClampMacro(OrientationMode, int, ViewDependent, ScreenAligned);
  vtkGetMacro(OrientationMode, int);
  void SetOrientationModeToViewDependent() { this->SetOrientationMode(ViewDependent); }
  void SetOrientationModeToFixed() { this->SetOrientationMode(Fixed); }
  void SetOrientationModeToScreenAligned() { this->SetOrientationMode(ScreenAligned); }
  const char* GetOrientationModeAsString();
  ///@}

  /**
   * The template-to-data matrix for Fixed mode (copied). It must be finite,
   * affine (last row 0 0 0 1) and invertible; otherwise it is rejected with
   * an error and the previous matrix is kept.
   */
  void SetTemplateMatrix(vtkMatrix4x4* matrix);

  ///@{
  /**
   * The Fixed mode's matrix as a box, the way ParaView's box widget
   * (InteractiveBox) gives one: the unit box [0, 1]^3 scaled by BoxScale,
   * rotated by BoxRotation (degrees: about z, then x, then y, as vtkProp3D)
   * and moved to BoxPosition; the template box lies on it. Setting any of
   * the three sets the template matrix from all three (SetTemplateMatrix's
   * checks apply: a zero scale is rejected). Defaults 0, 0 and 1: not
   * applied until one is set.
   */
  void SetBoxPosition(double x, double y, double z);
  vtkGetVector3Macro(BoxPosition, double);
  void SetBoxRotation(double x, double y, double z);
  vtkGetVector3Macro(BoxRotation, double);
  void SetBoxScale(double x, double y, double z);
  vtkGetVector3Macro(BoxScale, double);
  ///@}

  /**
   * The matrix used by the last UpdateTemplateMatrix (in Fixed mode: the
   * matrix given to SetTemplateMatrix). Identity before the first update.
   */
  vtkMatrix4x4* GetTemplateMatrix();

  /**
   * Computes M for a view. viewVector is the unit vector from the surface
   * point toward the eye in data space (parallel projection: minus the
   * direction of projection). Ignored in Fixed mode. Returns false, leaving
   * the matrix as it was, when the result would not be usable (non-finite
   * input or a singular matrix).
   */
  bool UpdateTemplateMatrix(const double viewVector[3]);

  /**
   * As above, with the camera's right vector in data space (needed by
   * ScreenAligned mode, which fails without it; the other modes ignore it).
   */
  bool UpdateTemplateMatrix(const double viewVector[3], const double rightVector[3]);

  /**
   * The current template (updated on demand: regenerated only when the
   * angle, the resolution or the regions changed).
   */
  vtkImageData* GetTemplate();

  /// The template source this peel owns.
  vtkPeelTemplateSource* GetTemplateSource();

  /**
   * The axis-aligned bounds (data space) of the template box under the
   * current matrix.
   */
  void GetTemplateBounds(double bounds[6]);

  /**
   * The axis-aligned bounds (data space) of everything the peel can show of
   * a volume with the given bounds under the current matrix: the volume's
   * bounds united with the part of the template box that the flap can carry
   * the volume's material into (a curling flap: the part of the box no
   * farther from the hinge than the volume's flap material). However
   * large the template box, nothing outside these bounds is drawn, so
   * renderers and vtkPeelDeformFilter need look no further. Without a usable
   * matrix: the volume's bounds.
   */
  void GetPeeledBounds(const double volumeBounds[6], double bounds[6]);

  /**
   * As GetPeeledBounds, for every matrix the peel can take as the camera
   * moves: a Fixed peel's GetPeeledBounds; a view-dependent box turns about
   * its normal (a screen-aligned one about the surface point), so it is
   * bounded by the sphere around its centre that holds every turn, and no
   * further from the centre than the volume's farthest corner stretched by
   * the box's aspect ratio (the flap moves material about the hinge through
   * the centre, which stretches distances from it by at most that). For a
   * renderer's clipping range, which must hold the flap from any view.
   */
  void GetViewIndependentPeeledBounds(const double volumeBounds[6], double bounds[6]);

protected:
  vtkPeel();
  ~vtkPeel() override;

  double SurfacePoint[3];
  double Normal[3];
  double HalfExtents[3];
  double Depth;
  int OrientationMode;
  double BoxPosition[3];
  double BoxRotation[3];
  double BoxScale[3];

private:
  vtkPeel(const vtkPeel&) = delete;
  void ApplyBox();
  void operator=(const vtkPeel&) = delete;

  vtkNew<vtkPeelTemplateSource> TemplateSource;
  vtkNew<vtkMatrix4x4> FixedMatrix;
  vtkNew<vtkMatrix4x4> CurrentMatrix;
  double PreviousXAxis[3];
};

#endif
