#include "vtkPeelRepresentation.h"

#include "vtkActor.h"
#include "vtkInteractorObserver.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPeel.h"
#include "vtkPeelCameraOrientation.h"
#include "vtkPeelOutlineGeometry.h"
#include "vtkPeelPicker.h"
#include "vtkPeelStack.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPeelRepresentation);

using vtkPeelOutlineGeometry::BoxEdges;
using vtkPeelOutlineGeometry::PropMatrix;

//------------------------------------------------------------------------------
vtkPeelRepresentation::vtkPeelRepresentation()
  : Peel(vtkPeel::New())
  , Volume(nullptr)
  , OutlineVisibility(true)
  , AnimationDuration(1.0)
  , AnimationStart(0.0)
  , AnimationTarget(0.0)
  , Animating(false)
  , MinimumHalfExtent(0.5)
  , GrabPoint{ 0.0, 0.0, 0.0 }
  , ScaleDirection{ 0.0, 0.0, 0.0 }
  , LastEventPosition{ 0.0, 0.0 }
  , EdgeTolerance(6)
  , MultiplePeels(false)
{
  this->InteractionState = Outside;
  this->Picker->SetVolumeOpacityIsovalue(0.05);
  this->Picker->PickFromListOn();

  this->OutlinePoints->SetNumberOfPoints(8);
  for (vtkIdType i = 0; i < 8; ++i)
  {
    this->OutlinePoints->SetPoint(i, 0.0, 0.0, 0.0);
  }
  this->Outline->SetPoints(this->OutlinePoints);
  vtkPeelOutlineGeometry::SetBoxLines(this->Outline);
  this->OutlineMapper->SetInputData(this->Outline);
  this->OutlineActor->SetMapper(this->OutlineMapper);
  this->OutlineProperty->SetColor(0.2, 0.4, 1.0);
  this->OutlineProperty->SetLineWidth(2.0);
  this->OutlineProperty->LightingOff();
  this->OutlineActor->SetProperty(this->OutlineProperty);
  this->OtherOutlinesMapper->SetInputData(this->OtherOutlines);
  this->OtherOutlinesActor->SetMapper(this->OtherOutlinesMapper);
  this->OtherOutlineProperty->SetColor(0.6, 0.6, 0.7);
  this->OtherOutlineProperty->SetLineWidth(1.0);
  this->OtherOutlineProperty->LightingOff();
  this->OtherOutlinesActor->SetProperty(this->OtherOutlineProperty);
}

//------------------------------------------------------------------------------
vtkPeelRepresentation::~vtkPeelRepresentation()
{
  this->Peel->Delete();
  this->SetVolume(nullptr);
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::SetPeel(vtkPeel* peel)
{
  if (!peel || peel == this->Peel)
  {
    if (!peel)
    {
      vtkErrorMacro("SetPeel: the peel cannot be null.");
    }
    return;
  }
  peel->Register(this);
  this->Peel->UnRegister(this);
  this->Peel = peel;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkPeel* vtkPeelRepresentation::GetPeel()
{
  return this->Peel;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::SetPeels(vtkPeelStack* peels)
{
  if (peels != this->Peels)
  {
    this->Peels = peels;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPeelStack* vtkPeelRepresentation::GetPeels()
{
  return this->Peels;
}

//------------------------------------------------------------------------------
vtkPeelStack* vtkPeelRepresentation::GetEditedPeels()
{
  return this->Peels;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::SetVolume(vtkVolume* volume)
{
  if (volume == this->Volume)
  {
    return;
  }
  if (this->Volume)
  {
    this->Picker->DeletePickList(this->Volume);
    this->Volume->UnRegister(this);
  }
  this->Volume = volume;
  if (volume)
  {
    volume->Register(this);
    this->Picker->AddPickList(volume);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::SetPickOpacityThreshold(double threshold)
{
  threshold = std::min(1.0, std::max(0.0, threshold));
  if (threshold != this->Picker->GetVolumeOpacityIsovalue())
  {
    this->Picker->SetVolumeOpacityIsovalue(threshold);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkPeelRepresentation::GetPickOpacityThreshold()
{
  return this->Picker->GetVolumeOpacityIsovalue();
}

//------------------------------------------------------------------------------
bool vtkPeelRepresentation::PlaceAtDisplayPosition(int x, int y)
{
  if (!this->Renderer || !this->Volume)
  {
    vtkErrorMacro("PlaceAtDisplayPosition needs a renderer and a volume.");
    return false;
  }
  if (!this->Picker->Pick(x, y, 0.0, this->Renderer) || this->Picker->GetProp3D() != this->Volume)
  {
    return false;
  }
  double point[3], normal[3];
  if (!this->Picker->GetPickInDataCoordinates(point, normal))
  {
    return false;
  }
  this->Peel->SetSurfacePoint(point);
  this->Peel->SetNormal(normal);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::SetOutlineColor(double r, double g, double b)
{
  this->OutlineProperty->SetColor(r, g, b);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::StepAngle(double degrees)
{
  this->Peel->SetAngle(this->Peel->GetAngle() + degrees);
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::StepDepth(double amount)
{
  this->Peel->SetDepth(std::max(0.0, this->Peel->GetDepth() + amount));
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::StartAnimation(double time)
{
  if (this->Animating && this->AnimatedPeel != this->Peel)
  {
    // Another peel was selected while one opened: that one opens fully.
    this->AnimatedPeel->SetAngle(this->AnimationTarget);
    this->Animating = false;
  }
  this->AnimationTarget = this->Animating ? this->AnimationTarget : this->Peel->GetAngle();
  this->AnimationStart = time;
  this->Animating = this->AnimationTarget > 0.0;
  this->AnimatedPeel = this->Animating ? this->Peel : nullptr;
  this->Peel->SetAngle(0.0);
}

//------------------------------------------------------------------------------
bool vtkPeelRepresentation::AdvanceAnimation(double time)
{
  if (!this->Animating)
  {
    return false;
  }
  const double f =
    std::min(1.0, std::max(0.0, (time - this->AnimationStart) / this->AnimationDuration));
  this->AnimatedPeel->SetAngle(f * this->AnimationTarget);
  this->Animating = f < 1.0;
  if (!this->Animating)
  {
    this->AnimatedPeel = nullptr;
  }
  return this->Animating;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::ComputeCorners(double corners[8][3])
{
  this->ComputeCorners(this->Peel, corners);
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::ComputeCorners(vtkPeel* peel, double corners[8][3])
{
  vtkPeelOutlineGeometry::ComputeCorners(this->Volume, peel, corners);
}

//------------------------------------------------------------------------------
bool vtkPeelRepresentation::IsPeelDrawn()
{
  vtkPeelStack* peels = this->GetEditedPeels();
  return !this->MultiplePeels || !peels || peels->IndexOf(this->Peel) >= 0;
}

//------------------------------------------------------------------------------
int vtkPeelRepresentation::PickPeelBox(int x, int y)
{
  vtkPeelStack* peels = this->GetEditedPeels();
  if (!peels || !this->Renderer || !this->Renderer->IsActiveCameraCreated())
  {
    return -1;
  }
  // The ray through the display point (near to far plane), in world space.
  double nearPoint[4], farPoint[4];
  vtkInteractorObserver::ComputeDisplayToWorld(this->Renderer, x, y, 0.0, nearPoint);
  vtkInteractorObserver::ComputeDisplayToWorld(this->Renderer, x, y, 1.0, farPoint);
  return vtkPeelOutlineGeometry::PickBox(this->Volume, peels, nearPoint, farPoint);
}

//------------------------------------------------------------------------------
int vtkPeelRepresentation::Click(int x, int y, bool add)
{
  vtkPeelStack* peels = this->GetEditedPeels();
  if (!this->MultiplePeels || !peels)
  {
    return this->PlaceAtDisplayPosition(x, y) ? Placed : Nothing;
  }
  const int box = this->PickPeelBox(x, y);
  vtkPeel* hit = box >= 0 ? peels->GetPeel(box) : nullptr;
  if (!add && hit && hit != this->Peel)
  {
    this->SetPeel(hit);
    return Selected;
  }
  if (!add && hit)
  {
    return this->PlaceAtDisplayPosition(x, y) ? Placed : Nothing;
  }
  // A new peel like the selected one (or the selected peel itself, where
  // the stack no longer holds it), placed at the hit.
  vtkSmartPointer<vtkPeel> peel = this->Peel;
  if (this->IsPeelDrawn())
  {
    peel = vtkSmartPointer<vtkPeel>::New();
    peel->SetHalfExtents(this->Peel->GetHalfExtents());
    peel->SetDepth(this->Peel->GetDepth());
    peel->SetAngle(this->Peel->GetAngle());
    peel->SetOrientationMode(this->Peel->GetOrientationMode());
    const int* r = this->Peel->GetTemplateResolution();
    peel->SetTemplateResolution(r[0], r[1], r[2]);
    peel->SetThesisRegions(this->Peel->GetThesisRegions());
  }
  vtkSmartPointer<vtkPeel> selected = this->Peel;
  this->SetPeel(peel);
  if (!this->PlaceAtDisplayPosition(x, y) || !peels->AddPeel(peel))
  {
    this->SetPeel(selected);
    return Nothing;
  }
  return Added;
}

//------------------------------------------------------------------------------
bool vtkPeelRepresentation::RemoveSelectedPeel()
{
  vtkPeelStack* peels = this->GetEditedPeels();
  if (!this->MultiplePeels || !peels || !this->IsPeelDrawn())
  {
    return false;
  }
  peels->RemovePeel(this->Peel);
  // The last peel left is selected; with none left the peel stays, not
  // drawn, and the next click adds it again.
  if (peels->GetNumberOfPeels() > 0)
  {
    this->SetPeel(peels->GetPeel(peels->GetNumberOfPeels() - 1));
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
int vtkPeelRepresentation::ComputeInteractionState(int x, int y, int)
{
  if (this->InteractionState == Scaling)
  {
    return this->InteractionState;
  }
  this->InteractionState = Outside;
  // (vtkAbstractWidget asks on enabling too, maybe before any render.)
  if (!this->Renderer || !this->Renderer->IsActiveCameraCreated() || !this->OutlineVisibility ||
    !this->IsPeelDrawn())
  {
    return this->InteractionState;
  }
  // On the box: within EdgeTolerance pixels of one of its drawn edges.
  double corners[8][3], display[8][3];
  this->ComputeCorners(corners);
  for (int i = 0; i < 8; ++i)
  {
    vtkInteractorObserver::ComputeWorldToDisplay(
      this->Renderer, corners[i][0], corners[i][1], corners[i][2], display[i]);
  }
  const double q[2] = { static_cast<double>(x), static_cast<double>(y) };
  double best = this->EdgeTolerance;
  for (const auto& edge : BoxEdges)
  {
    double t;
    const double d =
      vtkPeelOutlineGeometry::SegmentDistance(q, display[edge[0]], display[edge[1]], t);
    if (d <= best)
    {
      best = d;
      for (int axis = 0; axis < 3; ++axis)
      {
        this->GrabPoint[axis] = (1.0 - t) * corners[edge[0]][axis] + t * corners[edge[1]][axis];
      }
      this->InteractionState = OnBox;
    }
  }
  return this->InteractionState;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::StartWidgetInteraction(double e[2])
{
  if (this->InteractionState != OnBox)
  {
    return;
  }
  // The scale direction in template axes: from the box centre to the grab
  // point (thesis §4.4).
  vtkNew<vtkMatrix4x4> toWorld, templateToWorld, worldToTemplate;
  PropMatrix(this->Volume, toWorld);
  vtkMatrix4x4::Multiply4x4(toWorld, this->Peel->GetTemplateMatrix(), templateToWorld);
  vtkMatrix4x4::Invert(templateToWorld, worldToTemplate);
  const double grab[4] = { this->GrabPoint[0], this->GrabPoint[1], this->GrabPoint[2], 1.0 };
  double u[4];
  worldToTemplate->MultiplyPoint(grab, u);
  const double* h = this->Peel->GetHalfExtents();
  double direction[3] = { u[0] * h[0], u[1] * h[1], u[2] * h[2] };
  if (!(vtkMath::Normalize(direction) > 0.0))
  {
    return;
  }
  std::copy(direction, direction + 3, this->ScaleDirection);
  this->LastEventPosition[0] = e[0];
  this->LastEventPosition[1] = e[1];
  this->InteractionState = Scaling;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::WidgetInteraction(double e[2])
{
  if (this->InteractionState != Scaling || !this->Renderer)
  {
    return;
  }
  // The cursor's motion in data space, at the grab point's depth.
  double grabDisplay[3], from[4], to[4];
  vtkInteractorObserver::ComputeWorldToDisplay(
    this->Renderer, this->GrabPoint[0], this->GrabPoint[1], this->GrabPoint[2], grabDisplay);
  vtkInteractorObserver::ComputeDisplayToWorld(
    this->Renderer, this->LastEventPosition[0], this->LastEventPosition[1], grabDisplay[2], from);
  vtkInteractorObserver::ComputeDisplayToWorld(this->Renderer, e[0], e[1], grabDisplay[2], to);
  this->LastEventPosition[0] = e[0];
  this->LastEventPosition[1] = e[1];
  vtkNew<vtkMatrix4x4> toWorld, toData;
  PropMatrix(this->Volume, toWorld);
  vtkMatrix4x4::Invert(toWorld, toData);
  const double motionWorld[4] = { to[0] - from[0], to[1] - from[1], to[2] - from[2], 0.0 };
  double motion[4];
  toData->MultiplyPoint(motionWorld, motion);
  // The scale direction in data space: template axes are the columns of M
  // divided by the half extents.
  vtkMatrix4x4* m = this->Peel->GetTemplateMatrix();
  const double* h = this->Peel->GetHalfExtents();
  double direction[3] = { 0.0, 0.0, 0.0 };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int r = 0; r < 3; ++r)
    {
      direction[r] += this->ScaleDirection[axis] * m->GetElement(r, axis) / h[axis];
    }
  }
  const double along = vtkMath::Dot(direction, motion);
  const double amount = std::sqrt(vtkMath::Dot(motion, motion));
  if (!(amount > 0.0) || along == 0.0 || !std::isfinite(along))
  {
    return;
  }
  // Each step's sign is the sign of the motion along the scale direction;
  // its size is the cursor's motion, shared among the axes as the direction
  // is.
  const double sign = along > 0.0 ? 1.0 : -1.0;
  double extents[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    extents[axis] = std::max(
      this->MinimumHalfExtent, h[axis] + sign * amount * std::abs(this->ScaleDirection[axis]));
  }
  this->Peel->SetHalfExtents(extents);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::EndWidgetInteraction(double[2])
{
  this->InteractionState = Outside;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::PlaceWidget(double bounds[6])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!(std::isfinite(bounds[2 * axis]) && std::isfinite(bounds[2 * axis + 1]) &&
          bounds[2 * axis] <= bounds[2 * axis + 1]))
    {
      vtkErrorMacro("PlaceWidget needs finite bounds (xmin, xmax, ymin, ymax, zmin, zmax) with "
                    "each minimum at most its maximum; got ("
        << bounds[0] << ", " << bounds[1] << ", " << bounds[2] << ", " << bounds[3] << ", "
        << bounds[4] << ", " << bounds[5] << "). The peel is left as it was.");
      return;
    }
  }
  double b[6], center[3];
  this->AdjustBounds(bounds, b, center);
  const double size[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
  this->Peel->SetSurfacePoint(center[0], center[1], b[5]);
  this->Peel->SetNormal(0.0, 0.0, 1.0);
  this->Peel->SetHalfExtents(std::max(0.25 * size[0], this->MinimumHalfExtent),
    std::max(0.25 * size[1], this->MinimumHalfExtent),
    std::max(0.25 * size[2], this->MinimumHalfExtent));
  this->Peel->SetDepth(0.25 * size[2]);
  std::copy(b, b + 6, this->InitialBounds);
  this->InitialLength = std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]);
  this->ValidPick = 1;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::BuildRepresentation()
{
  // Orient a view-dependent peel for this renderer's camera now, as the
  // mapper will later in the frame, so that the outline matches the peel.
  if (this->Renderer && this->Volume)
  {
    vtkPeelCameraOrientation::OrientPeel(this->Peel, this->Renderer, this->Volume);
  }
  double corners[8][3];
  this->ComputeCorners(corners);
  for (int i = 0; i < 8; ++i)
  {
    this->OutlinePoints->SetPoint(i, corners[i]);
  }
  this->OutlinePoints->Modified();
  this->Outline->Modified();
  // The other peels' outlines (MultiplePeels), oriented as the selected one.
  vtkPeelStack* peels = this->MultiplePeels ? this->GetEditedPeels() : nullptr;
  for (int p = 0; peels && this->Renderer && p < peels->GetNumberOfPeels(); ++p)
  {
    if (peels->GetPeel(p) != this->Peel)
    {
      vtkPeelCameraOrientation::OrientPeel(peels->GetPeel(p), this->Renderer, this->Volume);
    }
  }
  vtkPeelOutlineGeometry::BuildOutlines(this->Volume, peels, this->Peel, this->OtherOutlines);
  this->BuildTime.Modified();
}

//------------------------------------------------------------------------------
double* vtkPeelRepresentation::GetBounds()
{
  this->BuildRepresentation();
  return this->OutlineActor->GetBounds();
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::GetActors(vtkPropCollection* actors)
{
  this->OutlineActor->GetActors(actors);
  this->OtherOutlinesActor->GetActors(actors);
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  this->OutlineActor->ReleaseGraphicsResources(window);
  this->OtherOutlinesActor->ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
int vtkPeelRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  if (!this->Renderer)
  {
    this->Renderer = vtkRenderer::SafeDownCast(viewport);
  }
  this->BuildRepresentation();
  if (!this->OutlineVisibility)
  {
    return 0;
  }
  int count = this->IsPeelDrawn() ? this->OutlineActor->RenderOpaqueGeometry(viewport) : 0;
  if (this->OtherOutlines->GetNumberOfLines() > 0)
  {
    count += this->OtherOutlinesActor->RenderOpaqueGeometry(viewport);
  }
  return count;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkPeelRepresentation::HasTranslucentPolygonalGeometry()
{
  return 0;
}

//------------------------------------------------------------------------------
void vtkPeelRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Peel: " << this->Peel << "\n";
  os << indent << "Peels: " << this->Peels.Get() << "\n";
  os << indent << "Volume: " << this->Volume << "\n";
  os << indent << "PickOpacityThreshold: " << this->Picker->GetVolumeOpacityIsovalue() << "\n";
  os << indent << "OutlineVisibility: " << (this->OutlineVisibility ? "On" : "Off") << "\n";
  os << indent << "AnimationDuration: " << this->AnimationDuration << "\n";
  os << indent << "Animating: " << (this->Animating ? "true" : "false") << "\n";
  os << indent << "AnimatedPeel: " << this->AnimatedPeel.Get() << "\n";
  os << indent << "MinimumHalfExtent: " << this->MinimumHalfExtent << "\n";
  os << indent << "EdgeTolerance: " << this->EdgeTolerance << "\n";
  os << indent << "MultiplePeels: " << (this->MultiplePeels ? "On" : "Off") << "\n";
}
