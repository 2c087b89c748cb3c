/**
 * @class   vtkPeelWidget
 * @brief   Peel a volume with the mouse and the keyboard.
 *
 * vtkPeelWidget translates events for vtkPeelRepresentation, which does the
 * work (as vtkBoxWidget2 does for vtkBoxRepresentation):
 *
 * - Left click (press and release within ClickTolerance pixels) on the
 *   volume: places the peel on the first visible surface under the cursor
 *   (vtkPeelRepresentation::Click) and fires vtkCommand::PlacePointEvent.
 *   With the representation's MultiplePeels on, a click outside every
 *   peel's box (or any Shift+click) adds a peel there (PlacePointEvent), a
 *   click on another peel's box selects that peel (InteractionEvent), and
 *   Delete or BackSpace removes the selected peel. A left drag that does not start on the box
 *   goes to the interactor style (the camera rotates): once the cursor has
 *   moved more than ClickTolerance, the widget hands the style its press.
 * - Left drag on the outline of the peel's box: scales the box (thesis
 *   §4.4), firing Start/Interaction/EndInteractionEvent.
 * - Up / Down: angle plus / minus AngleStep degrees. Plus / Minus (also on
 *   the keypad): depth plus / minus DepthStep. "a": animate the opening from
 *   0 to the current angle over the representation's AnimationDuration
 *   (repeating timer; the template is regenerated each frame). "b": show or
 *   hide the box outline. Each fires vtkCommand::InteractionEvent; the
 *   widget keeps these keys (and their CharEvent) from the interactor style.
 *
 * Enable it with EnabledOn() after SetInteractor(); the representation needs
 * the volume (vtkPeelRepresentation::SetVolume).
 *
 * @sa
 * vtkPeelRepresentation vtkPeelVolumeMapper vtkPeel vtkBoxWidget2
 */

#ifndef vtkPeelWidget_h
#define vtkPeelWidget_h

#include "PeelAwayInteractionModule.h" // For export macro
#include "vtkAbstractWidget.h"

class vtkPeelRepresentation;

class PEELAWAYINTERACTION_EXPORT vtkPeelWidget : public vtkAbstractWidget
{
public:
  static vtkPeelWidget* New();
  vtkTypeMacro(vtkPeelWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The representation (vtkAbstractWidget takes a reference).
   */
  void SetRepresentation(vtkPeelRepresentation* representation);

  /// The representation, created on demand.
  vtkPeelRepresentation* GetPeelRepresentation();

  /// A vtkPeelRepresentation with its own peel.
  void CreateDefaultRepresentation() override;

  /// Disabling also stops a running opening animation's timer.
  void SetEnabled(int enabling) override;

  ///@{
  /**
   * Degrees per Up / Down key press. Default 5, range [0.01, 180].
   */
  vtkSetClampMacro(AngleStep, double, 0.01, 180.0);
  vtkGetMacro(AngleStep, double);
  ///@}

  ///@{
  /**
   * Depth change per Plus / Minus key press, data units. Default 1, range
   * [1e-6, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(DepthStep, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(DepthStep, double);
  ///@}

  ///@{
  /**
   * How far (pixels) the cursor may move between press and release for the
   * press to count as a click. Default 3, range [0, 100].
   */
  vtkSetClampMacro(ClickTolerance, int, 0, 100);
  vtkGetMacro(ClickTolerance, int);
  ///@}

  ///@{
  /**
   * Interval of the animation's repeating timer, milliseconds. Default 30,
   * range [1, 1000].
   */
  vtkSetClampMacro(AnimationInterval, int, 1, 1000);
  vtkGetMacro(AnimationInterval, int);
  ///@}

  /**
   * Starts the opening animation (what the "a" key does).
   */
  void Animate();

protected:
  vtkPeelWidget();
  ~vtkPeelWidget() override;

  enum WidgetStateType
  {
    Idle = 0,
    Pressed, // a press not on the box: a click if released in place
    Scaling
  };

  static void SelectAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void EndSelectAction(vtkAbstractWidget* widget);
  static void KeyAction(vtkAbstractWidget* widget);
  static void CharAction(vtkAbstractWidget* widget);
  static void TimerAction(vtkAbstractWidget* widget);

  void StopAnimationTimer();

  int WidgetState;
  int PressPosition[2];
  double AngleStep;
  double DepthStep;
  int ClickTolerance;
  int AnimationInterval;
  int AnimationTimerId;
  int ReaperTimerId;

private:
  vtkPeelWidget(const vtkPeelWidget&) = delete;
  void operator=(const vtkPeelWidget&) = delete;
};

#endif
