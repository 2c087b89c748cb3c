#include "vtkPeelWidget.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkEvent.h"
#include "vtkInteractorStyle.h"
#include "vtkObjectFactory.h"
#include "vtkPeelRepresentation.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkWidgetCallbackMapper.h"
#include "vtkWidgetEvent.h"

#include <cstdlib>
#include <string>

vtkStandardNewMacro(vtkPeelWidget);

//------------------------------------------------------------------------------
vtkPeelWidget::vtkPeelWidget()
  : WidgetState(Idle)
  , PressPosition{ 0, 0 }
  , AngleStep(5.0)
  , DepthStep(1.0)
  , ClickTolerance(3)
  , AnimationInterval(30)
  , AnimationTimerId(-1)
  , ReaperTimerId(-1)
{
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::LeftButtonPressEvent, vtkWidgetEvent::Select, this, vtkPeelWidget::SelectAction);
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, vtkPeelWidget::MoveAction);
  this->CallbackMapper->SetCallbackMethod(vtkCommand::LeftButtonReleaseEvent,
    vtkWidgetEvent::EndSelect, this, vtkPeelWidget::EndSelectAction);
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::KeyPressEvent, vtkWidgetEvent::ModifyEvent, this, vtkPeelWidget::KeyAction);
  // The characters of the widget's keys are kept from the interactor style
  // too (its "a" would switch vtkInteractorStyleSwitch to actor mode). The
  // widget event id only names the callback.
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::CharEvent, vtkWidgetEvent::Reset, this, vtkPeelWidget::CharAction);
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::TimerEvent, vtkWidgetEvent::TimedOut, this, vtkPeelWidget::TimerAction);
}

//------------------------------------------------------------------------------
vtkPeelWidget::~vtkPeelWidget() = default;

//------------------------------------------------------------------------------
void vtkPeelWidget::SetEnabled(int enabling)
{
  if (!enabling)
  {
    this->StopAnimationTimer();
    this->WidgetState = Idle;
  }
  this->Superclass::SetEnabled(enabling);
}

//------------------------------------------------------------------------------
void vtkPeelWidget::SetRepresentation(vtkPeelRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

//------------------------------------------------------------------------------
vtkPeelRepresentation* vtkPeelWidget::GetPeelRepresentation()
{
  if (!this->WidgetRep)
  {
    this->CreateDefaultRepresentation();
  }
  return vtkPeelRepresentation::SafeDownCast(this->WidgetRep);
}

//------------------------------------------------------------------------------
void vtkPeelWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
  {
    this->WidgetRep = vtkPeelRepresentation::New();
  }
}

//------------------------------------------------------------------------------
void vtkPeelWidget::SelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkPeelWidget*>(w);
  const int x = self->Interactor->GetEventPosition()[0];
  const int y = self->Interactor->GetEventPosition()[1];
  if (!self->CurrentRenderer || !self->CurrentRenderer->IsInViewport(x, y))
  {
    return;
  }
  vtkPeelRepresentation* rep = self->GetPeelRepresentation();
  rep->SetRenderer(self->CurrentRenderer);
  if (rep->ComputeInteractionState(x, y) == vtkPeelRepresentation::OnBox)
  {
    // Scaling: the widget takes the drag from the interactor style.
    self->WidgetState = Scaling;
    self->GrabFocus(self->EventCallbackCommand);
    double e[2] = { static_cast<double>(x), static_cast<double>(y) };
    rep->StartWidgetInteraction(e);
    self->EventCallbackCommand->SetAbortFlag(1);
    self->StartInteraction();
    self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
    return;
  }
  // Maybe a click, decided on release; the widget keeps the press from the
  // interactor style until the cursor moves (then it is the style's drag).
  self->WidgetState = Pressed;
  self->PressPosition[0] = x;
  self->PressPosition[1] = y;
  self->GrabFocus(self->EventCallbackCommand);
  self->EventCallbackCommand->SetAbortFlag(1);
}

//------------------------------------------------------------------------------
void vtkPeelWidget::MoveAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkPeelWidget*>(w);
  const int x = self->Interactor->GetEventPosition()[0];
  const int y = self->Interactor->GetEventPosition()[1];
  if (self->WidgetState == Pressed)
  {
    if (std::abs(x - self->PressPosition[0]) > self->ClickTolerance ||
      std::abs(y - self->PressPosition[1]) > self->ClickTolerance)
    {
      // A drag, not a click: hand the press to the interactor style (it
      // rotates the camera, say), as if it had had it all along.
      self->WidgetState = Idle;
      self->ReleaseFocus();
      if (auto* style = vtkInteractorStyle::SafeDownCast(self->Interactor->GetInteractorStyle()))
      {
        self->Interactor->SetEventPosition(self->PressPosition);
        style->OnLeftButtonDown();
        self->Interactor->SetEventPosition(x, y);
      }
    }
    else
    {
      self->EventCallbackCommand->SetAbortFlag(1);
    }
    return;
  }
  if (self->WidgetState != Scaling)
  {
    return;
  }
  double e[2] = { static_cast<double>(x), static_cast<double>(y) };
  self->GetPeelRepresentation()->WidgetInteraction(e);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->Render();
}

//------------------------------------------------------------------------------
void vtkPeelWidget::EndSelectAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkPeelWidget*>(w);
  const int x = self->Interactor->GetEventPosition()[0];
  const int y = self->Interactor->GetEventPosition()[1];
  vtkPeelRepresentation* rep = self->GetPeelRepresentation();
  if (self->WidgetState == Scaling)
  {
    double e[2] = { static_cast<double>(x), static_cast<double>(y) };
    rep->EndWidgetInteraction(e);
    self->WidgetState = Idle;
    self->ReleaseFocus();
    self->EventCallbackCommand->SetAbortFlag(1);
    self->EndInteraction();
    self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
    self->Render();
    return;
  }
  const bool click = self->WidgetState == Pressed;
  self->WidgetState = Idle;
  if (click)
  {
    self->ReleaseFocus();
    self->EventCallbackCommand->SetAbortFlag(1);
  }
  if (click && std::abs(x - self->PressPosition[0]) <= self->ClickTolerance &&
    std::abs(y - self->PressPosition[1]) <= self->ClickTolerance)
  {
    rep->SetRenderer(self->CurrentRenderer);
    // Shift adds a peel wherever the click hits (several peels).
    const int result = rep->Click(x, y, self->Interactor->GetShiftKey() != 0);
    if (result == vtkPeelRepresentation::Placed || result == vtkPeelRepresentation::Added)
    {
      self->InvokeEvent(vtkCommand::PlacePointEvent, nullptr);
      self->Render();
    }
    else if (result == vtkPeelRepresentation::Selected)
    {
      self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
      self->Render();
    }
  }
}

//------------------------------------------------------------------------------
namespace
{
enum class PeelKey
{
  None,
  AngleUp,
  AngleDown,
  DepthUp,
  DepthDown,
  Animate,
  ToggleOutline,
  RemovePeel
};

// The keys vtkPeelWidget answers (key symbols), the one table that both the
// key press and the character it types are matched against.
const struct
{
  const char* Key;
  PeelKey Action;
} PeelKeys[] = { { "Up", PeelKey::AngleUp }, { "Down", PeelKey::AngleDown },
  { "plus", PeelKey::DepthUp }, { "equal", PeelKey::DepthUp }, { "KP_Add", PeelKey::DepthUp },
  { "minus", PeelKey::DepthDown }, { "KP_Subtract", PeelKey::DepthDown }, { "a", PeelKey::Animate },
  { "b", PeelKey::ToggleOutline }, { "Delete", PeelKey::RemovePeel },
  { "BackSpace", PeelKey::RemovePeel } };

// What a key does; RemovePeel only where the representation edits several
// peels.
PeelKey FindKeyAction(const char* keySym, vtkPeelRepresentation* rep)
{
  const std::string key = keySym ? keySym : "";
  for (const auto& entry : PeelKeys)
  {
    if (key == entry.Key)
    {
      const bool several = rep && rep->GetMultiplePeels();
      return entry.Action != PeelKey::RemovePeel || several ? entry.Action : PeelKey::None;
    }
  }
  return PeelKey::None;
}
}

//------------------------------------------------------------------------------
void vtkPeelWidget::CharAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkPeelWidget*>(w);
  if (FindKeyAction(self->Interactor->GetKeySym(), self->GetPeelRepresentation()) != PeelKey::None)
  {
    self->EventCallbackCommand->SetAbortFlag(1);
  }
}

//------------------------------------------------------------------------------
void vtkPeelWidget::KeyAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkPeelWidget*>(w);
  vtkPeelRepresentation* rep = self->GetPeelRepresentation();
  switch (FindKeyAction(self->Interactor->GetKeySym(), rep))
  {
    case PeelKey::None:
      return;
    case PeelKey::AngleUp:
      rep->StepAngle(self->AngleStep);
      break;
    case PeelKey::AngleDown:
      rep->StepAngle(-self->AngleStep);
      break;
    case PeelKey::DepthUp:
      rep->StepDepth(self->DepthStep);
      break;
    case PeelKey::DepthDown:
      rep->StepDepth(-self->DepthStep);
      break;
    case PeelKey::Animate:
      self->Animate();
      break;
    case PeelKey::RemovePeel:
      rep->RemoveSelectedPeel();
      break;
    case PeelKey::ToggleOutline:
      rep->SetOutlineVisibility(!rep->GetOutlineVisibility());
      break;
  }
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->Render();
}

//------------------------------------------------------------------------------
void vtkPeelWidget::Animate()
{
  vtkPeelRepresentation* rep = this->GetPeelRepresentation();
  rep->StartAnimation(vtkTimerLog::GetUniversalTime());
  if (rep->GetAnimating() && this->Interactor && this->AnimationTimerId < 0)
  {
    this->AnimationTimerId = this->Interactor->CreateRepeatingTimer(this->AnimationInterval);
  }
}

//------------------------------------------------------------------------------
void vtkPeelWidget::TimerAction(vtkAbstractWidget* w)
{
  auto* self = static_cast<vtkPeelWidget*>(w);
  const int* id = static_cast<int*>(self->CallData);
  if (!id)
  {
    return;
  }
  vtkPeelRepresentation* rep = self->GetPeelRepresentation();
  if (self->ReaperTimerId >= 0 && *id == self->ReaperTimerId)
  {
    // The one-shot timer that retires the finished animation's timer: from
    // here (another timer's callback) destroying it is safe.
    self->ReaperTimerId = -1;
    if (!rep->GetAnimating() && self->AnimationTimerId >= 0)
    {
      self->Interactor->DestroyTimer(self->AnimationTimerId);
      self->AnimationTimerId = -1;
    }
    self->EventCallbackCommand->SetAbortFlag(1);
    return;
  }
  if (self->AnimationTimerId < 0 || *id != self->AnimationTimerId || !rep->GetAnimating())
  {
    return; // another observer's timer, or a tick after the end
  }
  // VTK 9.1's X interactor frees a timer destroyed from its own TimerEvent
  // while it still iterates over it (a use after free), so a finished
  // animation asks a one-shot timer to destroy this one.
  if (!rep->AdvanceAnimation(vtkTimerLog::GetUniversalTime()) && self->ReaperTimerId < 0)
  {
    self->ReaperTimerId = self->Interactor->CreateOneShotTimer(1);
  }
  self->EventCallbackCommand->SetAbortFlag(1);
  self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  self->Render();
}

//------------------------------------------------------------------------------
void vtkPeelWidget::StopAnimationTimer()
{
  // Not from the timers' own callbacks (see TimerAction).
  if (this->Interactor)
  {
    if (this->AnimationTimerId >= 0)
    {
      this->Interactor->DestroyTimer(this->AnimationTimerId);
    }
    if (this->ReaperTimerId >= 0)
    {
      this->Interactor->DestroyTimer(this->ReaperTimerId);
    }
  }
  this->AnimationTimerId = -1;
  this->ReaperTimerId = -1;
}

//------------------------------------------------------------------------------
void vtkPeelWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AngleStep: " << this->AngleStep << "\n";
  os << indent << "DepthStep: " << this->DepthStep << "\n";
  os << indent << "ClickTolerance: " << this->ClickTolerance << "\n";
  os << indent << "AnimationInterval: " << this->AnimationInterval << "\n";
}
