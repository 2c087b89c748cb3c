/**
 * @class   vtkPeelContexts
 * @brief   the peel's GPU state per render window and per volume
 *
 * One vtkPeelVolumeMapper may draw into several windows (one volume in two
 * renderers, or two volumes sharing the mapper), and each window is its own
 * OpenGL context: textures made in one cannot be read in another. The peel's
 * textures are therefore kept per window (a vtkPeelTextures each, uploaded
 * there only when a template changed), and the shader replacements per
 * volume shader property (a vtkPeelShaderInjector each), so that each
 * window and each volume renders as if the mapper were its alone. A
 * window's textures live until that window releases its graphics resources.
 *
 * This is a private helper of vtkPeelVolumeMapper.
 *
 * @sa
 * vtkPeelVolumeMapper vtkPeelTextures vtkPeelShaderInjector
 */

#ifndef vtkPeelContexts_h
#define vtkPeelContexts_h

#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkType.h"         // For vtkIdType
#include "vtkWeakPointer.h"  // For vtkWeakPointer

#include <map> // For std::map

class vtkCommand;
class vtkObject;
class vtkPeelShaderInjector;
class vtkPeelTextures;
class vtkShaderProperty;
class vtkWindow;

class vtkPeelContexts
{
public:
  /// The ErrorEvent of every window's textures is said as owner's error,
  /// "Rendering without the peel: ...".
  explicit vtkPeelContexts(vtkObject* owner);
  ~vtkPeelContexts();

  /// The textures of a window (made on first use).
  vtkPeelTextures* GetTextures(vtkWindow* window);

  /// The injector of a volume's shader property (made on first use).
  vtkPeelShaderInjector* GetInjector(vtkShaderProperty* property);

  /// Releases a window's textures. Null, which VTK passes where a renderer
  /// had no window yet, releases nothing.
  void Release(vtkWindow* window);

  /// Removes the replacements from every shader property.
  void RemoveShaders();

  /// Template uploads in all windows.
  vtkIdType GetNumberOfTemplateUploads();

private:
  vtkPeelContexts(const vtkPeelContexts&) = delete;
  void operator=(const vtkPeelContexts&) = delete;

  vtkSmartPointer<vtkCommand> TextureErrors;
  // Made when the mapper is: each window's textures are instances of its
  // class (an object factory's override at that time holds for all).
  vtkSmartPointer<vtkPeelTextures> Prototype;
  std::map<vtkWindow*, vtkSmartPointer<vtkPeelTextures>> Textures;
  struct PropertyInjector
  {
    vtkWeakPointer<vtkShaderProperty> Property;
    vtkSmartPointer<vtkPeelShaderInjector> Injector;
  };
  std::map<vtkShaderProperty*, PropertyInjector> Injectors;
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelContexts.h
