#include "vtkPeelSurfacePickHelper.h"

#include "vtkObjectFactory.h"
#include "vtkPeelVolumeRepresentation.h"

vtkStandardNewMacro(vtkPeelSurfacePickHelper);

//------------------------------------------------------------------------------
vtkPeelSurfacePickHelper::vtkPeelSurfacePickHelper() = default;

//------------------------------------------------------------------------------
vtkPeelSurfacePickHelper::~vtkPeelSurfacePickHelper() = default;

//------------------------------------------------------------------------------
void vtkPeelSurfacePickHelper::SetRepresentation(vtkPeelVolumeRepresentation* representation)
{
  if (this->Representation != representation)
  {
    this->Representation = representation;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPeelVolumeRepresentation* vtkPeelSurfacePickHelper::GetRepresentation()
{
  return this->Representation;
}

//------------------------------------------------------------------------------
void vtkPeelSurfacePickHelper::Update()
{
  this->SurfacePicked = 0;
  if (!this->Representation)
  {
    vtkErrorMacro("No Peel Volume representation to pick.");
    return;
  }
  double point[3], normal[3];
  if (this->Representation->PickSurface(this->NearPoint, this->FarPoint, point, normal))
  {
    for (int i = 0; i < 3; ++i)
    {
      this->SurfacePoint[i] = point[i];
      this->Normal[i] = normal[i];
    }
    this->SurfacePicked = 1;
  }
}

//------------------------------------------------------------------------------
void vtkPeelSurfacePickHelper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Representation: " << this->Representation.GetPointer() << "\n";
  os << indent << "NearPoint: " << this->NearPoint[0] << " " << this->NearPoint[1] << " "
     << this->NearPoint[2] << "\n";
  os << indent << "FarPoint: " << this->FarPoint[0] << " " << this->FarPoint[1] << " "
     << this->FarPoint[2] << "\n";
  os << indent << "SurfacePicked: " << this->SurfacePicked << "\n";
  os << indent << "SurfacePoint: " << this->SurfacePoint[0] << " " << this->SurfacePoint[1] << " "
     << this->SurfacePoint[2] << "\n";
  os << indent << "Normal: " << this->Normal[0] << " " << this->Normal[1] << " " << this->Normal[2]
     << "\n";
}
