#include "vtkPeelCameraOrientation.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPeel.h"
#include "vtkPeelCameraMath.h"
#include "vtkPeelMatrix.h"
#include "vtkProp3D.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkPeelCameraOrientation);

namespace
{
bool CameraAndInverse(
  vtkRenderer* ren, vtkProp3D* prop, vtkPeelMath::CameraView& view, glm::dmat4& worldToData)
{
  if (!ren || !prop || !ren->GetActiveCamera())
  {
    return false;
  }
  vtkCamera* camera = ren->GetActiveCamera();
  const double* position = camera->GetPosition();
  const double* dop = camera->GetDirectionOfProjection();
  const double* up = camera->GetViewUp();
  view.Position = glm::dvec3(position[0], position[1], position[2]);
  view.DirectionOfProjection = glm::dvec3(dop[0], dop[1], dop[2]);
  view.ViewUp = glm::dvec3(up[0], up[1], up[2]);
  view.Parallel = camera->GetParallelProjection() != 0;
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(prop->GetMatrix(), inverse);
  worldToData = vtkPeelMatrix::ToGlm(inverse);
  return true;
}
}

//------------------------------------------------------------------------------
bool vtkPeelCameraOrientation::ComputeViewVector(
  vtkRenderer* ren, vtkProp3D* prop, const double surfacePoint[3], double view[3])
{
  vtkPeelMath::CameraView camera;
  glm::dmat4 worldToData;
  if (!surfacePoint || !CameraAndInverse(ren, prop, camera, worldToData))
  {
    return false;
  }
  const glm::dvec3 v = vtkPeelMath::ViewVectorInData(
    camera, worldToData, glm::dvec3(surfacePoint[0], surfacePoint[1], surfacePoint[2]));
  for (int axis = 0; axis < 3; ++axis)
  {
    view[axis] = v[axis];
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelCameraOrientation::OrientPeel(vtkPeel* peel, vtkRenderer* ren, vtkProp3D* prop)
{
  vtkPeelMath::CameraView camera;
  glm::dmat4 worldToData;
  if (!peel || !CameraAndInverse(ren, prop, camera, worldToData))
  {
    return false;
  }
  const double* p = peel->GetSurfacePoint();
  const glm::dvec3 v =
    vtkPeelMath::ViewVectorInData(camera, worldToData, glm::dvec3(p[0], p[1], p[2]));
  const glm::dvec3 r = vtkPeelMath::RightVectorInData(camera, worldToData);
  const double view[3] = { v.x, v.y, v.z };
  const double right[3] = { r.x, r.y, r.z };
  return peel->UpdateTemplateMatrix(view, right);
}

//------------------------------------------------------------------------------
void vtkPeelCameraOrientation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
