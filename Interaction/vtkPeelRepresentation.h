/**
 * @class   vtkPeelRepresentation
 * @brief   Geometry, picking and the peel's state for vtkPeelWidget.
 *
 * vtkPeelRepresentation owns what the peel widget does (docs/DESIGN.md §3.4.4,
 * thesis §4.4): it places its vtkPeel on the first visible surface under a
 * display position (vtkPeelPicker, so that a click on a peeled view hits the
 * opening's floor or the flap, never the peeled-away material) with the
 * outward normal there; it scales the peel's box by drags on it (the scale
 * direction is the vector from the box centre to the grab point, each
 * step's sign that of its dot product with the cursor motion); it steps the
 * angle and depth; it animates the opening from 0 to the chosen angle; and
 * it draws the template box's outline (thesis: a blue box), oriented as the
 * renderer orients the peel in the same frame.
 *
 * The volume to peel is set with SetVolume; its mapper should be a
 * vtkPeelVolumeMapper that draws this representation's peel (GetPeel).
 *
 * With MultiplePeels on, the representation edits a stack of peels
 * (vtkPeelStack; SetPeels, which a vtkPeelVolumeMapper and a
 * vtkPeelDeformFilter can share): Click adds a peel to it where it hits a
 * surface outside every template box, selects the peel whose box it hits
 * (the nearest along the ray), places the selected peel when it hits that
 * peel's box, and always adds one when asked to; RemoveSelectedPeel
 * removes the selected peel from the stack. The selected peel is GetPeel():
 * scaling, angle, depth and animation act on it; its outline is drawn in
 * the outline property, the others' in the other-outline property.
 * Picking and placement need the renderer (SetRenderer), which
 * vtkPeelWidget sets.
 *
 * @sa
 * vtkPeelWidget vtkPeel vtkPeelStack vtkPeelPicker vtkPeelVolumeMapper vtkBoxRepresentation
 */

#ifndef vtkPeelRepresentation_h
#define vtkPeelRepresentation_h

#include "PeelAwayInteractionModule.h" // For export macro
#include "vtkNew.h"                    // For vtkNew
#include "vtkSmartPointer.h"           // For AnimatedPeel, Peels
#include "vtkWidgetRepresentation.h"

class vtkActor;
class vtkPeel;
class vtkPeelPicker;
class vtkPeelStack;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkProperty;
class vtkVolume;

class PEELAWAYINTERACTION_EXPORT vtkPeelRepresentation : public vtkWidgetRepresentation
{
public:
  static vtkPeelRepresentation* New();
  vtkTypeMacro(vtkPeelRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The peel this representation places, scales and animates. Default: a
   * peel of its own; set one to share it with a mapper. Never null.
   */
  void SetPeel(vtkPeel* peel);
  vtkPeel* GetPeel();
  ///@}

  ///@{
  /**
   * The peels that MultiplePeels edits: the representation adds, removes
   * and selects peels there, and draws their outlines. Give it the stack
   * that draws them (vtkPeelVolumeMapper::GetPeels, or a stack shared with
   * SetPeels): the representation edits peels and knows nothing of who
   * draws them. Default none: MultiplePeels has nothing to edit and a click
   * places the one peel.
   */
  void SetPeels(vtkPeelStack* peels);
  vtkPeelStack* GetPeels();
  ///@}

  ///@{
  /**
   * The volume that is peeled and picked. Default none (nothing can be
   * placed).
   */
  void SetVolume(vtkVolume* volume);
  vtkGetObjectMacro(Volume, vtkVolume);
  ///@}

  ///@{
  /**
   * Scalar opacity above which a sample counts as the surface when placing
   * the peel (vtkVolumePicker's isovalue). Default 0.05, range [0, 1].
   */
  void SetPickOpacityThreshold(double threshold);
  double GetPickOpacityThreshold();
  ///@}

  /**
   * Places the peel on the first visible surface under display position
   * (x, y): surface point and outward normal from the pick. Returns whether
   * a surface was hit; the peel is unchanged otherwise.
   */
  bool PlaceAtDisplayPosition(int x, int y);

  ///@{
  /**
   * Whether the representation edits several peels (see above). Default off:
   * one peel, which every click places.
   */
  vtkSetMacro(MultiplePeels, bool);
  vtkGetMacro(MultiplePeels, bool);
  vtkBooleanMacro(MultiplePeels, bool);
  ///@}

  enum ClickResults
  {
    Nothing = 0,
    Placed,
    Added,
    Selected
  };

  /**
   * A click at display position (x, y), as vtkPeelWidget reports it: places
   * the peel (one peel), or, with MultiplePeels, selects the peel whose box
   * the click hits, places the selected peel when its own box is hit, and
   * adds a peel (a copy of the selected one's size, depth, angle and
   * orientation mode, placed at the hit) where the click hits a surface
   * outside every box or add is true. Returns what it did.
   */
  int Click(int x, int y, bool add = false);

  /**
   * With MultiplePeels: removes the selected peel from the edited stack
   * and selects the peel added last of those left. Returns whether a peel
   * was removed.
   */
  bool RemoveSelectedPeel();

  /**
   * The index in the edited stack of the peel whose template box the ray
   * through display position (x, y) meets first, or -1.
   */
  int PickPeelBox(int x, int y);

  ///@{
  /**
   * Whether the template box's outline is drawn. Default on.
   */
  vtkSetMacro(OutlineVisibility, bool);
  vtkGetMacro(OutlineVisibility, bool);
  vtkBooleanMacro(OutlineVisibility, bool);
  ///@}

  ///@{
  /**
   * The outline's property (colour, line width). Default blue (0.2, 0.4,
   * 1), line width 2.
   */
  vtkGetObjectMacro(OutlineProperty, vtkProperty);
  void SetOutlineColor(double r, double g, double b);
  ///@}

  /**
   * The property of the outlines of the peels that are not selected
   * (MultiplePeels). Default grey (0.6, 0.6, 0.7), line width 1.
   */
  vtkGetObjectMacro(OtherOutlineProperty, vtkProperty);

  /**
   * Adds degrees to the peel's angle (clamped to [0, 180] by vtkPeel).
   */
  void StepAngle(double degrees);

  /**
   * Adds to the peel's depth (data units), never below 0.
   */
  void StepDepth(double amount);

  ///@{
  /**
   * Duration of the opening animation in seconds. Default 1, range [0.01,
   * 60].
   */
  vtkSetClampMacro(AnimationDuration, double, 0.01, 60.0);
  vtkGetMacro(AnimationDuration, double);
  ///@}

  /**
   * Starts opening the peel from 0 to its current angle (the chosen one);
   * time is in seconds, on any clock that AdvanceAnimation uses too. The
   * animation stays with this peel when another one is selected meanwhile;
   * starting it again on another peel opens the first one fully at once.
   */
  void StartAnimation(double time);

  /**
   * Sets the angle for the given time of a running animation (the template
   * is regenerated on the next render). Returns whether the animation is
   * still running after this step.
   */
  bool AdvanceAnimation(double time);

  /// Whether an opening animation is running.
  vtkGetMacro(Animating, bool);

  enum InteractionStateType
  {
    Outside = 0,
    OnBox,
    Scaling
  };

  /**
   * OnBox where the display position lies on the drawn outline of the
   * template box (within EdgeTolerance pixels of an edge; the grab point is
   * the nearest point of that edge), else Outside. Elsewhere, clicks place
   * the peel: inside the box's silhouette too, so that a click through an
   * opening reaches its floor.
   */
  int ComputeInteractionState(int x, int y, int modify = 0) override;

  ///@{
  /**
   * Drag scaling (thesis §4.4). Start records the grab point on the box;
   * each WidgetInteraction scales the half extents along the direction from
   * the box centre to it by the cursor's motion. The box never collapses or
   * inverts: a half extent stays at least MinimumHalfExtent.
   */
  void StartWidgetInteraction(double e[2]) override;
  void WidgetInteraction(double e[2]) override;
  void EndWidgetInteraction(double e[2]) override;
  ///@}

  ///@{
  /**
   * How close (pixels) the cursor must come to one of the outline's edges
   * to grab the box. Default 6, range [1, 100].
   */
  vtkSetClampMacro(EdgeTolerance, int, 1, 100);
  vtkGetMacro(EdgeTolerance, int);
  ///@}

  ///@{
  /**
   * Smallest half extent drag scaling leaves (data units). Default 0.5,
   * range [1e-6, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(MinimumHalfExtent, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumHalfExtent, double);
  ///@}

  /**
   * Places the peel at the top (+z) centre of the bounds, normal +z, with
   * half extents a quarter of the bounds' size (VTK's PlaceWidget).
   */
  void PlaceWidget(double bounds[6]) override;

  ///@{
  /// vtkWidgetRepresentation and vtkProp API.
  void BuildRepresentation() override;
  double* GetBounds() override;
  void GetActors(vtkPropCollection* actors) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override;
  ///@}

protected:
  vtkPeelRepresentation();
  ~vtkPeelRepresentation() override;

  /// The template box's corners in world coordinates (8 points, x fastest).
  void ComputeCorners(double corners[8][3]);

  vtkPeel* Peel;
  vtkVolume* Volume;
  vtkNew<vtkPeelPicker> Picker;
  bool OutlineVisibility;
  vtkNew<vtkPoints> OutlinePoints;
  vtkNew<vtkPolyData> Outline;
  vtkNew<vtkPolyDataMapper> OutlineMapper;
  vtkNew<vtkActor> OutlineActor;
  vtkNew<vtkProperty> OutlineProperty;
  bool MultiplePeels;
  vtkNew<vtkPolyData> OtherOutlines;
  vtkNew<vtkPolyDataMapper> OtherOutlinesMapper;
  vtkNew<vtkActor> OtherOutlinesActor;
  vtkNew<vtkProperty> OtherOutlineProperty;

  /// The stack MultiplePeels edits (see SetPeels), or null.
  vtkPeelStack* GetEditedPeels();
  vtkSmartPointer<vtkPeelStack> Peels;
  /// Whether the selected peel is drawn (always with one peel).
  bool IsPeelDrawn();
  /// The box corners (world) of any peel.
  void ComputeCorners(vtkPeel* peel, double corners[8][3]);
  double AnimationDuration;
  // The peel being opened: the animation stays with it when another peel is
  // selected meanwhile.
  vtkSmartPointer<vtkPeel> AnimatedPeel;
  double AnimationStart;
  double AnimationTarget;
  bool Animating;
  double MinimumHalfExtent;
  // Drag scaling: the grab point and the scale direction in template axes.
  double GrabPoint[3];
  double ScaleDirection[3];
  double LastEventPosition[2];
  int EdgeTolerance;

private:
  vtkPeelRepresentation(const vtkPeelRepresentation&) = delete;
  void operator=(const vtkPeelRepresentation&) = delete;
};

#endif
