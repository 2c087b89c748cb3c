#include "vtkPeelContexts.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPeelShaderInjector.h"
#include "vtkPeelTextures.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkWindow.h"

#include <string>

//------------------------------------------------------------------------------
vtkPeelContexts::vtkPeelContexts(vtkObject* owner)
  : Prototype(vtkSmartPointer<vtkPeelTextures>::New())
{
  vtkNew<vtkCallbackCommand> onTextureError;
  onTextureError->SetClientData(owner);
  onTextureError->SetCallback(
    [](vtkObject*, unsigned long, void* self, void* message)
    {
      // The event carries VTK's whole report ("ERROR: In file, line ...\n
      // class (address): text"): keep the text.
      std::string text = message ? static_cast<const char*>(message) : "";
      const std::size_t at = text.find("): ");
      text = at == std::string::npos ? text : text.substr(at + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      vtkErrorWithObjectMacro(
        static_cast<vtkObject*>(self), "Rendering without the peel: " << text);
    });
  this->TextureErrors = onTextureError;
}

//------------------------------------------------------------------------------
vtkPeelContexts::~vtkPeelContexts()
{
  this->RemoveShaders();
}

//------------------------------------------------------------------------------
vtkPeelTextures* vtkPeelContexts::GetTextures(vtkWindow* window)
{
  auto& textures = this->Textures[window];
  if (!textures)
  {
    textures.TakeReference(this->Prototype->NewInstance());
    textures->AddObserver(vtkCommand::ErrorEvent, this->TextureErrors);
  }
  return textures;
}

//------------------------------------------------------------------------------
vtkPeelShaderInjector* vtkPeelContexts::GetInjector(vtkShaderProperty* property)
{
  // A property freed since is not this one, even at the same address.
  for (auto it = this->Injectors.begin(); it != this->Injectors.end();)
  {
    it = it->second.Property ? std::next(it) : this->Injectors.erase(it);
  }
  PropertyInjector& entry = this->Injectors[property];
  if (!entry.Injector)
  {
    entry.Property = property;
    entry.Injector = vtkSmartPointer<vtkPeelShaderInjector>::New();
  }
  return entry.Injector;
}

//------------------------------------------------------------------------------
void vtkPeelContexts::Release(vtkWindow* window)
{
  // The textures object stays, without GL resources: what it said of a bad
  // template is not said again when the window draws once more.
  auto it = this->Textures.find(window);
  if (window && it != this->Textures.end())
  {
    it->second->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
void vtkPeelContexts::RemoveShaders()
{
  for (auto& entry : this->Injectors)
  {
    entry.second.Injector->Remove();
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkPeelContexts::GetNumberOfTemplateUploads()
{
  vtkIdType uploads = 0;
  for (auto& entry : this->Textures)
  {
    uploads += entry.second->GetNumberOfTemplateUploads();
  }
  return uploads;
}
