#include "vtkPeelDirectionFold.h"

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelMatrix.h"
#include "vtkVolume.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkPeelDirectionFold::vtkPeelDirectionFold()
{
  this->StandIn->SetUserMatrix(this->StandMatrix);
}

//------------------------------------------------------------------------------
vtkPeelDirectionFold::~vtkPeelDirectionFold() = default;

//------------------------------------------------------------------------------
vtkVolume* vtkPeelDirectionFold::Stand(vtkVolume* vol, vtkImageData* input)
{
  this->UserVolume = vol;
  this->Folding = input && !input->GetDirectionMatrix()->IsIdentity();
  if (!this->Folding)
  {
    this->GridToData = glm::dmat4(1.0);
    return vol;
  }
  // The ray caster's copy starts its extent at 0, its origin moved to the
  // grid's first point: the direction turns the grid about that point.
  const int* extent = input->GetExtent();
  double first[3];
  input->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], first);
  this->GridToData = vtkPeelMatrix::GridToData(first, input->GetDirectionMatrix());
  vtkNew<vtkMatrix4x4> fold;
  vtkPeelMatrix::FromGlm(this->GridToData, fold);
  vtkNew<vtkMatrix4x4> matrix;
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), fold, matrix);
  const double* now = this->StandMatrix->GetData();
  if (!std::equal(now, now + 16, matrix->GetData()))
  {
    this->StandMatrix->DeepCopy(matrix);
  }
  this->StandIn->SetProperty(vol->GetProperty());
  this->StandIn->SetShaderProperty(vol->GetShaderProperty());
  this->StandIn->SetPropertyKeys(vol->GetPropertyKeys());
  this->StandIn->SetAllocatedRenderTime(vol->GetAllocatedRenderTime(), nullptr);
  return this->StandIn;
}

//------------------------------------------------------------------------------
vtkVolume* vtkPeelDirectionFold::User(vtkVolume* drawn) const
{
  return drawn == this->StandIn.Get() && this->UserVolume ? this->UserVolume : drawn;
}

//------------------------------------------------------------------------------
void vtkPeelDirectionFold::Align(vtkDataSet* clone) const
{
  auto* image = vtkImageData::SafeDownCast(clone);
  if (this->Folding && image && !image->GetDirectionMatrix()->IsIdentity())
  {
    vtkNew<vtkMatrix3x3> identity;
    image->SetDirectionMatrix(identity);
  }
}
