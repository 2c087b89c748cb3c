#include "vtkPeelOutlineGeometry.h"

#include "vtkCellArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkPeelStack.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>

namespace vtkPeelOutlineGeometry
{
const int BoxEdges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 }, { 4, 6 },
  { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

//------------------------------------------------------------------------------
double SegmentDistance(const double q[2], const double a[2], const double b[2], double& t)
{
  const double d[2] = { b[0] - a[0], b[1] - a[1] };
  const double length2 = d[0] * d[0] + d[1] * d[1];
  t = length2 > 0.0 ? ((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / length2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  const double c[2] = { a[0] + t * d[0] - q[0], a[1] + t * d[1] - q[1] };
  return std::sqrt(c[0] * c[0] + c[1] * c[1]);
}

//------------------------------------------------------------------------------
void PropMatrix(vtkVolume* volume, vtkMatrix4x4* matrix)
{
  if (volume)
  {
    matrix->DeepCopy(volume->GetMatrix());
  }
  else
  {
    matrix->Identity();
  }
}

//------------------------------------------------------------------------------
void ComputeCorners(vtkVolume* volume, vtkPeel* peel, double corners[8][3])
{
  vtkNew<vtkMatrix4x4> toWorld, templateToWorld;
  PropMatrix(volume, toWorld);
  vtkMatrix4x4::Multiply4x4(toWorld, peel->GetTemplateMatrix(), templateToWorld);
  for (int i = 0; i < 8; ++i)
  {
    const double u[4] = { (i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0, 1.0 };
    double w[4];
    templateToWorld->MultiplyPoint(u, w);
    for (int axis = 0; axis < 3; ++axis)
    {
      corners[i][axis] = w[axis] / w[3];
    }
  }
}

//------------------------------------------------------------------------------
int PickBox(
  vtkVolume* volume, vtkPeelStack* peels, const double nearPoint[4], const double farPoint[4])
{
  vtkNew<vtkMatrix4x4> toWorld;
  PropMatrix(volume, toWorld);
  int best = -1;
  double bestEntry = VTK_DOUBLE_MAX;
  for (int i = 0; i < peels->GetNumberOfPeels(); ++i)
  {
    // The ray in the peel's template space, and its slab test against the
    // box [-1, 1]^3.
    vtkNew<vtkMatrix4x4> templateToWorld, worldToTemplate;
    vtkMatrix4x4::Multiply4x4(toWorld, peels->GetPeel(i)->GetTemplateMatrix(), templateToWorld);
    vtkMatrix4x4::Invert(templateToWorld, worldToTemplate);
    double a[4], b[4];
    worldToTemplate->MultiplyPoint(nearPoint, a);
    worldToTemplate->MultiplyPoint(farPoint, b);
    double entry = 0.0, exit = 1.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double from = a[axis] / a[3], d = b[axis] / b[3] - from;
      if (std::abs(d) < 1e-300)
      {
        if (std::abs(from) > 1.0)
        {
          entry = 2.0;
        }
        continue;
      }
      const double t0 = (-1.0 - from) / d, t1 = (1.0 - from) / d;
      entry = std::max(entry, std::min(t0, t1));
      exit = std::min(exit, std::max(t0, t1));
    }
    if (entry <= exit && entry < bestEntry)
    {
      bestEntry = entry;
      best = i;
    }
  }
  return best;
}

//------------------------------------------------------------------------------
void SetBoxLines(vtkPolyData* outline)
{
  vtkNew<vtkCellArray> lines;
  for (const auto& edge : BoxEdges)
  {
    const vtkIdType ids[2] = { edge[0], edge[1] };
    lines->InsertNextCell(2, ids);
  }
  outline->SetLines(lines);
}

//------------------------------------------------------------------------------
void BuildOutlines(vtkVolume* volume, vtkPeelStack* peels, vtkPeel* skip, vtkPolyData* outlines)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (int p = 0; peels && p < peels->GetNumberOfPeels(); ++p)
  {
    vtkPeel* peel = peels->GetPeel(p);
    if (peel == skip)
    {
      continue;
    }
    double corners[8][3];
    ComputeCorners(volume, peel, corners);
    const vtkIdType first = points->GetNumberOfPoints();
    for (int i = 0; i < 8; ++i)
    {
      points->InsertNextPoint(corners[i]);
    }
    for (const auto& edge : BoxEdges)
    {
      const vtkIdType ids[2] = { first + edge[0], first + edge[1] };
      lines->InsertNextCell(2, ids);
    }
  }
  outlines->SetPoints(points);
  outlines->SetLines(lines);
}
}
