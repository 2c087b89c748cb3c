/**
 * @class   vtkPeelPicker
 * @brief   A volume picker that sees the peel: the first visible surface of
 * a peeled volume.
 *
 * vtkPeelPicker is a vtkVolumePicker that, for volumes drawn by a
 * vtkPeelVolumeMapper with an active peel, casts its ray through the same
 * template-aware sampling function the renderer uses (docs/DESIGN.md §3.3, the
 * peel's template matrix of the last render, the mapper's region mode, the
 * separate transfer function of flap material). A pick on a peeled view so
 * hits what is visible, the opening's floor or the flap, and never the
 * material that was peeled away; rays cover the template box too, so the
 * flap is pickable where it lies outside the volume's bounds.
 *
 * As for vtkVolumePicker, the surface is where the scalar opacity first
 * exceeds VolumeOpacityIsovalue (default 0.05). GetPickNormal() is the
 * outward surface normal, minus the normalised gradient of the peeled
 * function (central differences, one voxel), so it points out of the
 * material toward the viewer; GetPickPosition() is in world coordinates.
 * Other props, and peel mappers without an active peel, are picked as
 * vtkVolumePicker picks them.
 *
 * Images VTK's picker cannot sample (empty, no point scalars, fewer values
 * than points, a zero or non-finite spacing), non-finite rays and pickable
 * props with a non-finite matrix (VTK's picker crashes on all of them) give
 * no pick and one error, repeated only when the problem changes. Before it
 * samples a peeled volume the picker orients the mapper's peels for the
 * renderer it picks in, as that renderer's mapper does when it draws, so a
 * peel shared by several windows picks what this window shows.
 *
 * @sa
 * vtkVolumePicker vtkPeelVolumeMapper vtkPeelRepresentation
 */

#ifndef vtkPeelPicker_h
#define vtkPeelPicker_h

#include "PeelAwayRenderingModule.h" // For export macro
#include "vtkVolumePicker.h"

#include <string> // For LastProblem

class PEELAWAYRENDERING_EXPORT vtkPeelPicker : public vtkVolumePicker
{
public:
  static vtkPeelPicker* New();
  vtkTypeMacro(vtkPeelPicker, vtkVolumePicker);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Ray step through a peeled volume, as a fraction of the smallest voxel
   * spacing. Default 0.25, range [0.01, 1].
   */
  vtkSetClampMacro(SampleFraction, double, 0.01, 1.0);
  vtkGetMacro(SampleFraction, double);
  ///@}

  /**
   * Whether the last pick went through a peel's sampling rules (true) or
   * was a plain vtkVolumePicker pick.
   */
  vtkGetMacro(PeelPicked, bool);

  /**
   * The last pick's position and outward normal in the picked prop's data
   * coordinates, as a peel's surface point and normal are given: the
   * position by the inverse of the prop's matrix, the normal by the
   * matrix's transpose, normalised. Returns false, leaving both unchanged,
   * when nothing was picked or the matrix maps them to no finite point or
   * direction.
   */
  bool GetPickInDataCoordinates(double point[3], double normal[3]);

protected:
  vtkPeelPicker();
  ~vtkPeelPicker() override;

  void ResetPickInfo() override;
  int Pick3DInternal(vtkRenderer* ren, double p1World[4], double p2World[4]) override;
  double IntersectVolumeWithLine(const double p1[3], const double p2[3], double t1, double t2,
    vtkProp3D* prop, vtkAbstractVolumeMapper* mapper) override;

  double SampleFraction;
  bool PeelPicked;

private:
  void ReportProblem(const std::string& problem);
  std::string LastProblem;

  vtkPeelPicker(const vtkPeelPicker&) = delete;
  void operator=(const vtkPeelPicker&) = delete;
};

#endif
