#include "vtkPeelStack.h"

#include "vtkCallbackCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPeel.h"
#include "vtkPeelMath.h"
#include "vtkPeelMatrix.h"
#include "vtkPointData.h"

#include <algorithm>

vtkStandardNewMacro(vtkPeelStack);

//------------------------------------------------------------------------------
vtkPeelStack::vtkPeelStack() = default;

//------------------------------------------------------------------------------
vtkPeelStack::~vtkPeelStack() = default;

//------------------------------------------------------------------------------
bool vtkPeelStack::AddPeel(vtkPeel* peel)
{
  if (!peel)
  {
    vtkErrorMacro("AddPeel: the peel is null.");
    return false;
  }
  if (this->IndexOf(peel) >= 0)
  {
    vtkErrorMacro("AddPeel: this peel is already applied (peel " << this->IndexOf(peel) << ").");
    return false;
  }
  if (this->GetNumberOfPeels() >= GetMaximumNumberOfPeels())
  {
    vtkErrorMacro("AddPeel: " << GetMaximumNumberOfPeels()
                              << " peels are applied already, the most a volume can have.");
    return false;
  }
  this->Peels.emplace_back(peel);
  this->MembershipChanged();
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelStack::RemovePeel(vtkPeel* peel)
{
  const int i = this->IndexOf(peel);
  if (i >= 0)
  {
    this->Peels.erase(this->Peels.begin() + i);
    this->MembershipChanged();
  }
}

//------------------------------------------------------------------------------
void vtkPeelStack::RemoveAllPeels()
{
  if (!this->Peels.empty())
  {
    this->Peels.clear();
    this->MembershipChanged();
  }
}

//------------------------------------------------------------------------------
void vtkPeelStack::SetPeel(vtkPeel* peel)
{
  if (this->GetNumberOfPeels() == (peel ? 1 : 0) && (!peel || this->Peels[0] == peel))
  {
    return;
  }
  this->Peels.clear();
  if (peel)
  {
    this->Peels.emplace_back(peel);
  }
  this->MembershipChanged();
}

//------------------------------------------------------------------------------
void vtkPeelStack::MembershipChanged()
{
  this->MembershipTime.Modified();
  this->Modified();
  this->InvokeEvent(MembershipChangedEvent);
}

//------------------------------------------------------------------------------
bool vtkPeelStack::Hold(
  vtkObject* owner, vtkPeelStack*& held, unsigned long& observer, vtkPeelStack* stack)
{
  if (stack == held)
  {
    return false;
  }
  if (held)
  {
    held->RemoveObserver(observer);
    held->UnRegister(owner);
  }
  held = stack;
  observer = 0;
  if (stack)
  {
    stack->Register(owner);
    vtkNew<vtkCallbackCommand> onMembership;
    onMembership->SetClientData(owner);
    onMembership->SetCallback([](vtkObject*, unsigned long, void* who, void*)
      { static_cast<vtkObject*>(who)->Modified(); });
    observer = stack->AddObserver(MembershipChangedEvent, onMembership);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkPeel* vtkPeelStack::GetPeel(int i)
{
  return (i >= 0 && i < this->GetNumberOfPeels()) ? this->Peels[i].Get() : nullptr;
}

//------------------------------------------------------------------------------
int vtkPeelStack::IndexOf(vtkPeel* peel)
{
  for (int i = 0; i < this->GetNumberOfPeels(); ++i)
  {
    if (this->Peels[i] == peel)
    {
      return i;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPeelStack::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (const auto& peel : this->Peels)
  {
    t = std::max({ t, peel->GetMTime(), peel->GetTemplateMatrix()->GetMTime() });
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkPeelStack::GrowBounds(
  const double volumeBounds[6], double bounds[6], void (vtkPeel::*grow)(const double[6], double[6]))
{
  // Each peel shows what the peels below it show: grow in their order.
  double below[6];
  std::copy(volumeBounds, volumeBounds + 6, below);
  std::copy(volumeBounds, volumeBounds + 6, bounds);
  for (const auto& peel : this->Peels)
  {
    (peel.Get()->*grow)(below, bounds);
    std::copy(bounds, bounds + 6, below);
  }
}

//------------------------------------------------------------------------------
void vtkPeelStack::GetPeeledBounds(const double volumeBounds[6], double bounds[6])
{
  this->GetPeeledBounds(volumeBounds, bounds, nullptr);
}

//------------------------------------------------------------------------------
void vtkPeelStack::GetPeeledBounds(
  const double volumeBounds[6], double bounds[6], vtkMatrix4x4* dataToFrame)
{
  const glm::dmat4 frame = dataToFrame ? vtkPeelMatrix::ToGlm(dataToFrame) : glm::dmat4(1.0);
  // Each peel shows what the peels below it show: grow in their order.
  std::copy(volumeBounds, volumeBounds + 6, bounds);
  for (const auto& peel : this->Peels)
  {
    double below[6];
    std::copy(bounds, bounds + 6, below);
    vtkPeelMath::PeeledBounds(frame * vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix()),
      peel->IsRigid(), vtkPeelMath::AngleFromDegrees<double>(peel->GetAngle()), below, bounds);
  }
}

//------------------------------------------------------------------------------
void vtkPeelStack::GetTemplateBounds(double bounds[6], vtkMatrix4x4* dataToFrame)
{
  const glm::dmat4 frame = dataToFrame ? vtkPeelMatrix::ToGlm(dataToFrame) : glm::dmat4(1.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = VTK_DOUBLE_MAX;
    bounds[2 * axis + 1] = -VTK_DOUBLE_MAX;
  }
  for (const auto& peel : this->Peels)
  {
    const glm::dmat4 m = vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix());
    if (vtkPeelMath::IsUsableTemplateMatrix(m))
    {
      vtkPeelMath::UniteMovedBox(frame * m, glm::dvec3(-1.0), glm::dvec3(1.0), bounds);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPeelStack::GetViewIndependentPeeledBounds(const double volumeBounds[6], double bounds[6])
{
  this->GrowBounds(volumeBounds, bounds, &vtkPeel::GetViewIndependentPeeledBounds);
}

//------------------------------------------------------------------------------
void vtkPeelStack::GetSourceBounds(const double box[6], double need[6])
{
  this->GetSourceBounds(box, need, nullptr);
}

//------------------------------------------------------------------------------
void vtkPeelStack::GetSourceBounds(const double box[6], double need[6], vtkMatrix4x4* dataToFrame)
{
  const glm::dmat4 frame = dataToFrame ? vtkPeelMatrix::ToGlm(dataToFrame) : glm::dmat4(1.0);
  std::copy(box, box + 6, need);
  for (int i = this->GetNumberOfPeels() - 1; i >= 0; --i)
  {
    vtkPeel* peel = this->Peels[i];
    const glm::dmat4 m = frame * vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix());
    if (!vtkPeelMath::IsUsableTemplateMatrix(m))
    {
      continue;
    }
    const double none[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    double templateBox[6];
    std::copy(none, none + 6, templateBox);
    vtkPeelMath::UniteMovedBox(m, glm::dvec3(-1.0), glm::dvec3(1.0), templateBox);
    double inside[6];
    std::copy(templateBox, templateBox + 6, inside);
    bool overlaps = true;
    for (int axis = 0; axis < 3; ++axis)
    {
      inside[2 * axis] = std::max(inside[2 * axis], need[2 * axis]);
      inside[2 * axis + 1] = std::min(inside[2 * axis + 1], need[2 * axis + 1]);
      overlaps = overlaps && inside[2 * axis] <= inside[2 * axis + 1];
    }
    if (!overlaps)
    {
      continue;
    }
    if (!peel->IsRigid())
    {
      // A curling flap's sources lie in its box: all of the box.
      std::copy(templateBox, templateBox + 6, inside);
      for (int axis = 0; axis < 3; ++axis)
      {
        need[2 * axis] = std::min(need[2 * axis], inside[2 * axis]);
        need[2 * axis + 1] = std::max(need[2 * axis + 1], inside[2 * axis + 1]);
      }
      continue;
    }
    const glm::dmat4 toSource = glm::inverse(
      vtkPeelMath::FlapMotion(m, vtkPeelMath::AngleFromDegrees<double>(peel->GetAngle())));
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec4 p(inside[(corner & 1) ? 1 : 0], inside[(corner & 2) ? 3 : 2],
        inside[(corner & 4) ? 5 : 4], 1.0);
      const glm::dvec4 q = toSource * p;
      for (int axis = 0; axis < 3; ++axis)
      {
        need[2 * axis] = std::min(need[2 * axis], q[axis]);
        need[2 * axis + 1] = std::max(need[2 * axis + 1], q[axis]);
      }
    }
  }
}

//------------------------------------------------------------------------------
std::vector<vtkPeelMath::PeelStage> vtkPeelStack::GetStages(std::vector<std::string>* problems)
{
  std::vector<vtkPeelMath::PeelStage> stages;
  const bool several = this->GetNumberOfPeels() > 1;
  for (int i = 0; i < this->GetNumberOfPeels(); ++i)
  {
    vtkPeel* peel = this->Peels[i];
    const std::string which = several ? "Peel " + std::to_string(i) : std::string("The peel");
    const glm::dmat4 m = vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix());
    vtkImageData* templ = peel->GetTemplate();
    auto* data = templ ? vtkFloatArray::SafeDownCast(templ->GetPointData()->GetScalars()) : nullptr;
    int dims[3] = { 0, 0, 0 };
    if (templ)
    {
      templ->GetDimensions(dims);
    }
    if (!vtkPeelMath::IsUsableTemplateMatrix(m))
    {
      if (problems)
      {
        problems->push_back(which + "'s template matrix is not finite and invertible");
      }
    }
    else if (!data || data->GetNumberOfComponents() != 4 || dims[0] < 2 || dims[1] < 2 ||
      dims[2] < 2 || data->GetNumberOfTuples() != templ->GetNumberOfPoints())
    {
      if (problems)
      {
        problems->push_back(which + "'s template has no 4-component float array");
      }
    }
    else
    {
      vtkPeelMath::PeelStage stage;
      stage.TemplateToData = m;
      stage.DataToTemplate = glm::inverse(m);
      stage.Grid.Values = data->GetPointer(0);
      stage.Grid.Size = glm::ivec3(dims[0], dims[1], dims[2]);
      stage.ThesisRegions = peel->GetThesisRegions();
      stages.push_back(stage);
    }
  }
  return stages;
}

//------------------------------------------------------------------------------
void vtkPeelStack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPeels: " << this->GetNumberOfPeels() << "\n";
  os << indent << "MembershipTime: " << this->GetMembershipTime() << "\n";
  for (int i = 0; i < this->GetNumberOfPeels(); ++i)
  {
    os << indent << "Peel " << i << ": " << this->Peels[i].Get() << "\n";
  }
}
