/**
 * @class   vtkPeelDirectionFold
 * @brief   draws an image with a direction matrix as the axis-aligned image that matrix places
 *
 * VTK's ray caster follows an image's direction matrix in some of its steps
 * and not in others: VTK 9.1 draws a turned image unlike the same object
 * placed by a vtkVolume UserMatrix, and a mirrored one not at all. The fold
 * gives the ray caster only what it draws right: its own copy of the input
 * (the transformed input, which shares the input's arrays) loses the
 * direction, and the volume it draws with is a stand-in whose matrix is the
 * user's volume matrix times the direction, turned about the grid's first
 * point. The user's input and volume are never changed.
 *
 * The ray caster's dataset space is then the image's grid space (first point
 * + index * spacing); GetGridToData takes it to data space, VTK's physical
 * space, where peels are given and the user's volume matrix applies.
 *
 * This is a private helper of vtkPeelVolumeMapper.
 *
 * @sa
 * vtkPeelVolumeMapper vtkImageData::GetDirectionMatrix
 */

#ifndef vtkPeelDirectionFold_h
#define vtkPeelDirectionFold_h

#include "vtkNew.h" // For vtkNew

#include <glm/glm.hpp> // For glm::dmat4

class vtkDataSet;
class vtkImageData;
class vtkMatrix4x4;
class vtkVolume;

class vtkPeelDirectionFold
{
public:
  vtkPeelDirectionFold();
  ~vtkPeelDirectionFold();

  /**
   * The volume to draw input with: vol itself where the input has no
   * direction to fold, else the stand-in, its property, shader property,
   * property keys and render time vol's, its matrix vol's times the
   * direction. Remembers which.
   */
  vtkVolume* Stand(vtkVolume* vol, vtkImageData* input);

  /// The user's volume behind what the ray caster draws with.
  vtkVolume* User(vtkVolume* drawn) const;

  /**
   * Removes the direction from the ray caster's copy of the input (it keeps
   * its origin, the grid's first point); nothing where Stand returned the
   * user's volume. Call before the copy is uploaded.
   */
  void Align(vtkDataSet* clone) const;

  /// The ray caster's dataset space to data space (identity without a fold).
  const glm::dmat4& GetGridToData() const { return this->GridToData; }

private:
  vtkPeelDirectionFold(const vtkPeelDirectionFold&) = delete;
  void operator=(const vtkPeelDirectionFold&) = delete;

  vtkNew<vtkVolume> StandIn;
  vtkNew<vtkMatrix4x4> StandMatrix;
  vtkVolume* UserVolume = nullptr;
  bool Folding = false;
  glm::dmat4 GridToData = glm::dmat4(1.0);
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelDirectionFold.h
