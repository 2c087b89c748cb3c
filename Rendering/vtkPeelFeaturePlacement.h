/**
 * @class   vtkPeelFeaturePlacement
 * @brief   places a peel automatically so that a segmented feature is revealed
 *
 * vtkPeelFeaturePlacement is the presentation mode of the thesis (§3.2.2,
 * §4.3, Alg. 4; docs/DESIGN.md §3.4.3): given a label image, a label and a
 * renderer's camera, it computes the peel that fully reveals the feature
 * from that view. It projects the feature with a first-hit cast (a grid of
 * rays over the feature's screen bounds, each stopping at the feature's
 * surface, as vtkPeelFeatureField and the mapper see it), and from the hits
 * sets the peel's box: ScreenAligned orientation (z toward the eye, x the
 * camera's right, so the peel bends the same way on screen from every
 * view), the hinge at the feature's left extreme, the cut plane through
 * the deepest first hit, the y half extent from the projected height and
 * x = z half extents = max(projected width, height of the outer surface
 * above the cut plane). See vtkPeelPlacementMath.h for why the hinge, and
 * not the centre, goes to the feature's edge.
 *
 * The outer surface is the first point along each ray where SurfaceImage
 * reaches SurfaceValue (without a surface image: any non-zero label). The
 * centre can also come from the feature's distance transform (the voxel
 * farthest from its surface, thesis Fig. 3.9 to 3.11): the opening is then
 * centred there, for comparison.
 *
 * With AutoUpdate on, the placement follows the camera: an observer on the
 * renderer's StartEvent places the peel again before each render whose
 * camera, size or inputs changed.
 *
 * Pair it with vtkPeelVolumeMapper's Feature alignment (the same feature
 * mask and label) so that the feature itself is not cut.
 *
 * @sa
 * vtkPeel vtkPeelVolumeMapper vtkPeelFeatureField
 */

#ifndef vtkPeelFeaturePlacement_h
#define vtkPeelFeaturePlacement_h

#include "PeelAwayRenderingModule.h" // For export macro
#include "vtkNew.h"                  // For vtkNew
#include "vtkObject.h"
#include "vtkPeelFeatureField.h" // For vtkNew<vtkPeelFeatureField>
#include "vtkWeakPointer.h"      // For vtkWeakPointer

#include <string> // For std::string

class vtkImageData;
class vtkPeel;
class vtkProp3D;
class vtkRenderer;

class PEELAWAYRENDERING_EXPORT vtkPeelFeaturePlacement : public vtkObject
{
public:
  static vtkPeelFeaturePlacement* New();
  vtkTypeMacro(vtkPeelFeaturePlacement, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The feature: a label image (single-component integer point scalars) and
   * the feature's label (default 1), named as vtkPeelVolumeMapper's and
   * vtkPeelDeformFilter's (see vtkPeelFeatureField). The mask is not
   * modified.
   */
  void SetFeatureMask(vtkImageData* mask);
  vtkImageData* GetFeatureMask();
  void SetFeatureLabel(int label);
  int GetFeatureLabel();
  ///@}

  ///@{
  /**
   * Deprecated: use SetFeatureMask, GetFeatureMask, SetFeatureLabel and
   * GetFeatureLabel, of which these are aliases.
   */
  void SetLabelImage(vtkImageData* labels) { this->SetFeatureMask(labels); }
  vtkImageData* GetLabelImage() { return this->GetFeatureMask(); }
  void SetLabel(int label) { this->SetFeatureLabel(label); }
  int GetLabel() { return this->GetFeatureLabel(); }
  ///@}

  ///@{
  /**
   * The image whose value SurfaceValue marks the outer surface (usually the
   * rendered volume, on the label image's grid or not) and that value.
   * Default none: the first non-zero label is the surface. NaN (the
   * default value) means where the prop's scalar opacity first rises above
   * 0 (what it draws), or, without a vtkVolume prop, the middle of the
   * surface image's scalar range.
   */
  virtual void SetSurfaceImage(vtkImageData* image);
  vtkGetObjectMacro(SurfaceImage, vtkImageData);
  vtkSetMacro(SurfaceValue, double);
  vtkGetMacro(SurfaceValue, double);
  ///@}

  ///@{
  /**
   * The peel to place (its orientation becomes ScreenAligned; its angle
   * and template are left as they are), the renderer whose active camera
   * is the view, and the prop (the volume) whose matrix maps the label
   * image's data space to the world (default none: identity).
   */
  virtual void SetPeel(vtkPeel* peel);
  vtkGetObjectMacro(Peel, vtkPeel);
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer();
  void SetProp(vtkProp3D* prop);
  vtkProp3D* GetProp();
  ///@}

  enum CenterModes
  {
    Extremes = 0,
    DistanceTransform = 1
  };

  ///@{
  /**
   * Where the opening is centred: Extremes (the default, thesis Alg. 4: the
   * box fitted to the projected feature, starting from the mean of its four
   * extreme first hits) or DistanceTransform (centred on the feature voxel
   * farthest from the feature's surface).
   */
  vtkSetClampMacro(CenterMode, int, Extremes, DistanceTransform);
  vtkGetMacro(CenterMode, int);
  void SetCenterModeToExtremes() { this->SetCenterMode(Extremes); }
  void SetCenterModeToDistanceTransform() { this->SetCenterMode(DistanceTransform); }
  const char* GetCenterModeAsString();
  ///@}

  ///@{
  /**
   * Rays per side of the grid cast over the feature's screen bounds (never
   * more than the renderer has pixels there). Default 256; clamped to
   * [2, 4096].
   */
  vtkSetClampMacro(RayResolution, int, 2, 4096);
  vtkGetMacro(RayResolution, int);
  ///@}

  ///@{
  /**
   * Margin added on every side of the box, in voxels of the label image (on
   * top of one ray spacing, which the cast cannot resolve). Default 1;
   * clamped to [0, 1000].
   */
  vtkSetClampMacro(Margin, double, 0.0, 1000.0);
  vtkGetMacro(Margin, double);
  ///@}

  ///@{
  /**
   * Place the peel again before each render whose camera, window size or
   * inputs changed (an observer on the renderer's StartEvent). Default off.
   */
  void SetAutoUpdate(bool autoUpdate);
  vtkGetMacro(AutoUpdate, bool);
  vtkBooleanMacro(AutoUpdate, bool);
  ///@}

  /**
   * Places the peel for the renderer's current camera. Returns false, with
   * an error, where something is missing or wrong (no peel, renderer or
   * usable label image) and, with a warning, where the feature is not in
   * view; the peel is then left as it was.
   */
  bool Update();

  /// Seconds the last Update took (the cast and the placement).
  vtkGetMacro(LastPlacementTime, double);

  /// Rays of the last Update that met the feature, and rays cast.
  vtkGetMacro(NumberOfFeatureHits, vtkIdType);
  vtkGetMacro(NumberOfRays, vtkIdType);

  /// The bounds (data space) of the feature's voxels; empty without a
  /// usable label image.
  void GetFeatureBounds(double bounds[6]);

  /// The distance-transform centre (data space) used by DistanceTransform.
  void GetDistanceTransformCenter(double center[3]);

  /// The mean of the last Update's four extreme first hits (thesis).
  vtkGetVector3Macro(ExtremeCenter, double);

protected:
  vtkPeelFeaturePlacement();
  ~vtkPeelFeaturePlacement() override;

  /// Bounds and distance-transform centre of the feature, when stale.
  bool UpdateFeatureGeometry();

  vtkImageData* SurfaceImage;
  double SurfaceValue;
  vtkPeel* Peel;
  int CenterMode;
  int RayResolution;
  double Margin;
  bool AutoUpdate;
  double LastPlacementTime;
  vtkIdType NumberOfFeatureHits;
  vtkIdType NumberOfRays;
  double ExtremeCenter[3];

private:
  vtkPeelFeaturePlacement(const vtkPeelFeaturePlacement&) = delete;
  void operator=(const vtkPeelFeaturePlacement&) = delete;

  /// Reports why Update placed nothing, once until the problem changes or
  /// a placement succeeds; returns false.
  bool Refuse(bool error, const std::string& problem);
  std::string LastProblem;

  static void OnRenderStart(vtkObject*, unsigned long, void* self, void*);

  vtkNew<vtkPeelFeatureField> Feature;
  vtkWeakPointer<vtkRenderer> Renderer;
  vtkWeakPointer<vtkProp3D> Prop;
  unsigned long Observer = 0;
  vtkMTimeType PlacedTime = 0; // the newest input time of the last placement
  int PlacedSize[2] = { 0, 0 };
  double FeatureBounds[6];
  double DistanceCenter[3];
  vtkMTimeType GeometryTime = 0;
};

#endif
