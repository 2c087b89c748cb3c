/**
 * @class   vtkPeelSteadyLights
 * @brief   copies of a renderer's lights that change only when the lighting does
 *
 * From VTK 9.2 on, VTK's ray caster rebuilds its shader whenever a light of
 * the renderer is newer than its last build. The renderer moves its
 * headlight to the camera on every frame the camera moves, so every turn of
 * the view would rebuild the shader, peel or not. While the ray caster
 * draws, Begin puts copies of the renderer's lights in their place and End
 * puts the originals back. A copy changes (and so rebuilds the shader) only
 * when what the ray caster reads from the light changes; a headlight's copy
 * is placed in camera coordinates, through the camera's light transform, so
 * that it follows the camera without changing. The ray caster's lighting is
 * the same as with the originals: a headlight always lights along the view.
 * Swapping the collection marks the renderer modified.
 *
 * This is a private helper of vtkPeelVolumeMapper.
 *
 * @sa
 * vtkPeelVolumeMapper vtkLight vtkRenderer::SetLightCollection
 */

#ifndef vtkPeelSteadyLights_h
#define vtkPeelSteadyLights_h

#include "vtkNew.h"          // For vtkNew
#include "vtkSmartPointer.h" // For vtkSmartPointer
#include "vtkWeakPointer.h"  // For vtkWeakPointer

#include <vector> // For std::vector

class vtkLight;
class vtkLightCollection;
class vtkRenderer;

class vtkPeelSteadyLights
{
public:
  vtkPeelSteadyLights();
  ~vtkPeelSteadyLights();

  /// Whether this VTK's ray caster rebuilds its shader when a light moves
  /// (9.2 and later): only then does Begin swap anything.
  static bool Needed();

  /// Puts the copies of the renderer's lights in their place.
  void Begin(vtkRenderer* ren);
  /// Puts the renderer's own lights back.
  void End();

private:
  vtkPeelSteadyLights(const vtkPeelSteadyLights&) = delete;
  void operator=(const vtkPeelSteadyLights&) = delete;

  /// Matches the copies to the lights, touching only what differs.
  void Update(vtkRenderer* ren);

  vtkNew<vtkLightCollection> Copies;
  std::vector<vtkSmartPointer<vtkLight>> Originals;
  vtkWeakPointer<vtkRenderer> CopiedFor;
  vtkWeakPointer<vtkRenderer> Swapped;
  vtkSmartPointer<vtkLightCollection> Held;
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelSteadyLights.h
