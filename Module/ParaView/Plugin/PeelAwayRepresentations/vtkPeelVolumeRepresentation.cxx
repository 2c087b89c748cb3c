#include "vtkPeelVolumeRepresentation.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPeel.h"
#include "vtkPeelPicker.h"
#include "vtkPeelStack.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkPeelVolumeRepresentation);

//------------------------------------------------------------------------------
vtkPeelVolumeRepresentation::vtkPeelVolumeRepresentation()
{
  vtkNew<vtkPeelVolumeMapper> mapper;
  // As ParaView's own volume mapper (vtkSmartVolumeMapper) samples: at the
  // input's spacing, adapted to the frame rate in interactive renders only
  // (ProcessViewRequest).
  mapper->LockSampleDistanceToInputSpacingOn();
  this->VolumeMapper = mapper;
  // Port 1: the feature mask for feature-aligned peels.
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkPeelVolumeRepresentation::~vtkPeelVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkPeelVolumeMapper* vtkPeelVolumeRepresentation::GetPeelMapper()
{
  return vtkPeelVolumeMapper::SafeDownCast(this->VolumeMapper);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::SetPeel(vtkPeel* peel)
{
  if (peel != this->FirstPeel)
  {
    this->FirstPeel = peel;
    this->UpdatePeels();
  }
}

//------------------------------------------------------------------------------
vtkPeel* vtkPeelVolumeRepresentation::GetPeel()
{
  return this->FirstPeel;
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::AddMorePeel(vtkPeel* peel)
{
  this->MorePeels.emplace_back(peel);
  this->UpdatePeels();
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::RemoveAllMorePeels()
{
  if (!this->MorePeels.empty())
  {
    this->MorePeels.clear();
    this->UpdatePeels();
  }
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::UpdatePeels()
{
  // The stack says what it refuses (a null peel, one given twice, one past
  // its limit).
  vtkPeelStack* stack = this->GetPeelMapper()->GetPeels();
  stack->RemoveAllPeels();
  if (this->FirstPeel)
  {
    stack->AddPeel(this->FirstPeel);
  }
  for (const auto& peel : this->MorePeels)
  {
    stack->AddPeel(peel);
  }
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::SetPeelEnabled(bool enabled)
{
  this->PeelEnabled = enabled;
  this->GetPeelMapper()->SetPeelEnabled(enabled && !this->Distributed);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::SetSamplingMode(int mode)
{
  this->GetPeelMapper()->SetSamplingMode(mode);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::SetSmoothRegions(bool smooth)
{
  this->GetPeelMapper()->SetSmoothRegions(smooth);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::SetAlignment(int alignment)
{
  this->GetPeelMapper()->SetAlignment(alignment);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::SetFeatureLabel(int label)
{
  this->GetPeelMapper()->SetFeatureLabel(label);
}

//------------------------------------------------------------------------------
int vtkPeelVolumeRepresentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkPeelVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Each rank draws its own piece; a flap carries material across pieces,
  // which no rank holds whole.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  this->Distributed = controller && controller->GetNumberOfProcesses() > 1;
  if (this->Distributed && this->GetPeelMapper()->GetPeels()->GetNumberOfPeels() > 0 &&
    !this->DistributedSaid)
  {
    vtkWarningMacro("Peel Volume draws the peel only when one rank holds the whole volume; with "
      << controller->GetNumberOfProcesses()
      << " ranks it draws the volume without the peel. The Peel Deform filter peels a "
         "volume split over ranks.");
    this->DistributedSaid = true;
  }
  this->SetPeelEnabled(this->PeelEnabled);
  // The mask stays where the volume is drawn (ParaView never delivers the
  // volume to a client), so the mapper reads it from this port. A copy, so
  // that the mapper holds this update's mask and never the pipeline's; made
  // anew only when the mask changed, since a new mask rebuilds the mapper's
  // feature field.
  vtkImageData* mask = inputVector[1]->GetNumberOfInformationObjects()
    ? vtkImageData::GetData(inputVector[1], 0)
    : nullptr;
  if (!mask)
  {
    this->FeatureMask = nullptr;
  }
  else if (mask != this->FeatureMaskSource || mask->GetMTime() != this->FeatureMaskTime)
  {
    this->FeatureMask = vtkSmartPointer<vtkImageData>::New();
    this->FeatureMask->ShallowCopy(mask);
  }
  this->FeatureMaskSource = mask;
  this->FeatureMaskTime = mask ? mask->GetMTime() : 0;
  this->GetPeelMapper()->SetFeatureMask(this->FeatureMask);
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkPeelVolumeRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // The render view asks for 5 frames per second in interactive renders
    // and 0.002 in still ones; vtkSmartVolumeMapper adapts its sample
    // distances from 1 frame per second on.
    auto* view = vtkPVRenderView::SafeDownCast(inInfo->Get(vtkPVView::VIEW()));
    vtkRenderWindow* window = view ? view->GetRenderWindow() : nullptr;
    this->GetPeelMapper()->SetAutoAdjustSampleDistances(
      window && window->GetDesiredUpdateRate() >= 1.0);
  }
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  vtkPeelStack* peels = this->GetPeelMapper()->GetPeels();
  // Only where the data is (a client holds none and has no bounds).
  if (request_type == vtkPVView::REQUEST_UPDATE() && peels->GetNumberOfPeels() > 0 &&
    !this->Distributed && vtkMath::AreBoundsInitialized(this->DataBounds))
  {
    double bounds[6];
    peels->GetViewIndependentPeeledBounds(this->DataBounds, bounds);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, bounds);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkPeelVolumeRepresentation::PickSurface(
  const double nearPoint[3], const double farPoint[3], double point[3], double normal[3])
{
  if (this->Distributed)
  {
    if (!this->DistributedPickSaid)
    {
      vtkWarningMacro("Peel Volume picks its surface only when one rank holds the whole volume.");
      this->DistributedPickSaid = true;
    }
    return false;
  }
  auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
  vtkRenderer* renderer = view ? view->GetRenderer() : nullptr;
  if (!renderer || !this->GetVisibility())
  {
    vtkErrorMacro("PickSurface needs the representation shown in a render view.");
    return false;
  }
  vtkNew<vtkPeelPicker> picker;
  picker->PickFromListOn();
  picker->AddPickList(this->Actor);
  // The pick is of this volume alone, whether or not ParaView's own
  // selection may pick it.
  const vtkTypeBool pickable = this->Actor->GetPickable();
  this->Actor->PickableOn();
  // Homogeneous: VTK's picker reads a fourth coordinate from these.
  double a[4] = { nearPoint[0], nearPoint[1], nearPoint[2], 1.0 };
  double b[4] = { farPoint[0], farPoint[1], farPoint[2], 1.0 };
  const int hit = picker->Pick3DPoint(a, b, renderer);
  this->Actor->SetPickable(pickable);
  return hit && picker->GetProp3D() == this->Actor &&
    picker->GetPickInDataCoordinates(point, normal);
}

//------------------------------------------------------------------------------
void vtkPeelVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PeelEnabled: " << this->PeelEnabled << "\n";
  os << indent << "Distributed: " << this->Distributed << "\n";
  os << indent << "Peel: " << this->FirstPeel << "\n";
  os << indent << "MorePeels: " << this->MorePeels.size() << "\n";
}
