// Private helper of vtkPeelRepresentation: the geometry of template boxes in
// the world (their corners, edges, outlines and the ray test that picks
// them), apart from the representation's state and interaction.
#ifndef vtkPeelOutlineGeometry_h
#define vtkPeelOutlineGeometry_h

class vtkMatrix4x4;
class vtkPeel;
class vtkPeelStack;
class vtkPolyData;
class vtkVolume;

namespace vtkPeelOutlineGeometry
{
/// The 12 edges of the box as pairs of corner indices (x fastest).
extern const int BoxEdges[12][2];

/// Distance from q to the segment [a, b] in the plane, and the segment's
/// parameter t of the closest point.
double SegmentDistance(const double q[2], const double a[2], const double b[2], double& t);

/// The volume's data-to-world matrix (identity without a volume).
void PropMatrix(vtkVolume* volume, vtkMatrix4x4* matrix);

/// The template box's corners of a peel in world coordinates (8 points,
/// x fastest), the volume's matrix applied.
void ComputeCorners(vtkVolume* volume, vtkPeel* peel, double corners[8][3]);

/// The index in peels of the peel whose template box the world ray from
/// nearPoint to farPoint (homogeneous) meets first, or -1.
int PickBox(
  vtkVolume* volume, vtkPeelStack* peels, const double nearPoint[4], const double farPoint[4]);

/// Lines along the 12 edges of 8 points (x fastest), for an outline whose
/// points are set later.
void SetBoxLines(vtkPolyData* outline);

/// The outlines of the peels of the stack, but skip, as one polydata.
void BuildOutlines(vtkVolume* volume, vtkPeelStack* peels, vtkPeel* skip, vtkPolyData* outlines);
}

#endif
