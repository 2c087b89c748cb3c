/**
 * @class   vtkPeelProxyGeometry
 * @brief   the ray caster's proxy box, grown to hold the flaps
 *
 * The ray caster draws a proxy box (the volume block's VolumeGeometry) and
 * starts its rays where they enter it. Flaps can carry material out of the
 * volume, so while peels render the proxy box is the union of the volume's
 * box and the parts of the template boxes the flaps can carry material
 * into (vtkPeel::GetPeeledBounds of each peel, applied to what the peels
 * below it show); Restore puts the volume's own box back. The ray caster
 * rewrites the geometry whenever it uploads the volume: Capture tells the
 * volume's box from the one installed here.
 *
 * This is a private helper of vtkPeelVolumeMapper.
 *
 * @sa
 * vtkPeelVolumeMapper vtkPeel
 */

#ifndef vtkPeelProxyGeometry_h
#define vtkPeelProxyGeometry_h

#include "vtkVolumeTexture.h" // For vtkVolumeTexture::VolumeBlock

#include <glm/glm.hpp> // For glm::dmat4

#include <vector> // For std::vector

class vtkMatrix4x4;
class vtkPeel;

class vtkPeelProxyGeometry
{
public:
  /// Remembers the block's geometry as the volume's, unless it is the box
  /// installed here.
  void Capture(vtkVolumeTexture::VolumeBlock* block);

  /**
   * Installs the union box for the peels on the block (marking the texture
   * uploaded when it changed, so that the ray caster rebuilds its proxy)
   * and returns it in texture coordinates (dataToTex) as the ray box. The
   * block's geometry is in the ray caster's dataset space; gridToData takes
   * it to data space, where the peels are.
   */
  void Install(vtkVolumeTexture* texture, vtkVolumeTexture::VolumeBlock* block,
    const std::vector<vtkPeel*>& peels, const glm::dmat4& gridToData, vtkMatrix4x4* dataToTex,
    float rayBoxMin[3], float rayBoxMax[3]);

  /// Puts the volume's own box back where the installed one still is.
  void Restore(vtkVolumeTexture* texture);

private:
  double Original[24] = {};
  double Installed[24] = {};
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelProxyGeometry.h
