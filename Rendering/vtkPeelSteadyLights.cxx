#include "vtkPeelSteadyLights.h"

#include "vtkCamera.h"
#include "vtkCollectionIterator.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkRenderer.h"
#include "vtkVersionMacros.h"

namespace
{
// What the ray caster reads from a light, apart from where it is.
void CopyLighting(vtkLight* from, vtkLight* to)
{
  to->SetSwitch(from->GetSwitch());
  to->SetLightType(from->GetLightType());
  to->SetPositional(from->GetPositional());
  to->SetIntensity(from->GetIntensity());
  to->SetAmbientColor(from->GetAmbientColor());
  to->SetDiffuseColor(from->GetDiffuseColor());
  to->SetSpecularColor(from->GetSpecularColor());
  to->SetAttenuationValues(from->GetAttenuationValues());
  to->SetExponent(from->GetExponent());
  to->SetConeAngle(from->GetConeAngle());
  to->SetShadowAttenuation(from->GetShadowAttenuation());
}

// camera: the renderer's when it moves its headlights to the camera.
void CopyPlacement(vtkLight* from, vtkLight* to, vtkCamera* camera)
{
  if (from->LightTypeIsHeadlight() && camera && !from->GetTransformMatrix())
  {
    // The camera's light frame puts (0, 0, 1) at the camera and the origin
    // at its focal point: where the renderer moves the headlight to.
    to->SetPosition(0.0, 0.0, 1.0);
    to->SetFocalPoint(0.0, 0.0, 0.0);
    to->SetTransformMatrix(camera->GetCameraLightTransformMatrix());
    return;
  }
  to->SetPosition(from->GetPosition());
  to->SetFocalPoint(from->GetFocalPoint());
  to->SetTransformMatrix(from->GetTransformMatrix());
}
}

//------------------------------------------------------------------------------
vtkPeelSteadyLights::vtkPeelSteadyLights() = default;

//------------------------------------------------------------------------------
vtkPeelSteadyLights::~vtkPeelSteadyLights()
{
  this->End();
}

//------------------------------------------------------------------------------
bool vtkPeelSteadyLights::Needed()
{
  return VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0);
}

//------------------------------------------------------------------------------
void vtkPeelSteadyLights::Begin(vtkRenderer* ren)
{
  if (!Needed() || !ren || this->Swapped)
  {
    return;
  }
  this->Update(ren);
  // The renderer releases its collection when another is set: held here
  // until End gives it back.
  this->Held = ren->GetLights();
  ren->SetLightCollection(this->Copies);
  this->Swapped = ren;
}

//------------------------------------------------------------------------------
void vtkPeelSteadyLights::End()
{
  if (this->Swapped && this->Held)
  {
    this->Swapped->SetLightCollection(this->Held);
  }
  this->Swapped = nullptr;
  this->Held = nullptr;
}

//------------------------------------------------------------------------------
void vtkPeelSteadyLights::Update(vtkRenderer* ren)
{
  std::vector<vtkSmartPointer<vtkLight>> lights;
  vtkLightCollection* collection = ren->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    lights.emplace_back(light);
  }
  // Another renderer or another set of lights: new copies, so that the ray
  // caster sees a collection newer than its shader.
  if (ren != this->CopiedFor || lights != this->Originals)
  {
    this->Copies->RemoveAllItems();
    for (size_t i = 0; i < lights.size(); ++i)
    {
      vtkNew<vtkLight> copy;
      this->Copies->AddItem(copy);
    }
    this->Originals = lights;
    this->CopiedFor = ren;
  }
  vtkCamera* camera =
    ren->GetLightFollowCamera() && ren->IsActiveCameraCreated() ? ren->GetActiveCamera() : nullptr;
  this->Copies->InitTraversal(it);
  for (const auto& light : lights)
  {
    vtkLight* copy = this->Copies->GetNextLight(it);
    CopyLighting(light, copy);
    CopyPlacement(light, copy, camera);
  }
}
