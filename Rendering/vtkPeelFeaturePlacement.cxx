#include "vtkPeelFeaturePlacement.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageEuclideanDistance.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPeel.h"
#include "vtkPeelFeatureField.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelMath.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelPickMath.h"
#include "vtkPeelPlacementMath.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkProp3D.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPeelFeaturePlacement);
vtkCxxSetObjectMacro(vtkPeelFeaturePlacement, SurfaceImage, vtkImageData);
vtkCxxSetObjectMacro(vtkPeelFeaturePlacement, Peel, vtkPeel);

namespace
{
using vtkPeelImageInterpolator::ArrayComponent;
using vtkPeelImageInterpolator::FeatureDistance;
using vtkPeelImageInterpolator::Interpolator;

/// Entry and exit parameters of the segment a + t (b - a) in the box
/// (empty: entry > exit).
glm::dvec2 SegmentBox(const glm::dvec3& a, const glm::dvec3& b, const double bounds[6])
{
  glm::dvec2 span(0.0, 1.0);
  return vtkPeelMath::ClipToBox(a, b, bounds, span.x, span.y) ? span : glm::dvec2(1.0, 0.0);
}

glm::dvec3 Project(const glm::dmat4& m, const glm::dvec3& p)
{
  const glm::dvec4 q = m * glm::dvec4(p, 1.0);
  return glm::dvec3(q) / q.w;
}
}

//------------------------------------------------------------------------------
vtkPeelFeaturePlacement::vtkPeelFeaturePlacement()
  : SurfaceImage(nullptr)
  , SurfaceValue(std::nan(""))
  , Peel(nullptr)
  , CenterMode(Extremes)
  , RayResolution(256)
  , Margin(1.0)
  , AutoUpdate(false)
  , LastPlacementTime(0.0)
  , NumberOfFeatureHits(0)
  , NumberOfRays(0)
  , ExtremeCenter{ 0.0, 0.0, 0.0 }
  , FeatureBounds{ 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 }
  , DistanceCenter{ 0.0, 0.0, 0.0 }
{
}

//------------------------------------------------------------------------------
vtkPeelFeaturePlacement::~vtkPeelFeaturePlacement()
{
  this->SetAutoUpdate(false);
  this->SetSurfaceImage(nullptr);
  this->SetPeel(nullptr);
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::SetFeatureMask(vtkImageData* mask)
{
  if (mask != this->Feature->GetMask())
  {
    this->Feature->SetMask(mask);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkPeelFeaturePlacement::GetFeatureMask()
{
  return this->Feature->GetMask();
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::SetFeatureLabel(int label)
{
  if (label != this->Feature->GetLabel())
  {
    this->Feature->SetLabel(label);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPeelFeaturePlacement::GetFeatureLabel()
{
  return this->Feature->GetLabel();
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::SetRenderer(vtkRenderer* renderer)
{
  if (renderer == this->Renderer)
  {
    return;
  }
  const bool autoUpdate = this->AutoUpdate;
  this->SetAutoUpdate(false);
  this->Renderer = renderer;
  this->SetAutoUpdate(autoUpdate);
  this->Modified();
}

//------------------------------------------------------------------------------
vtkRenderer* vtkPeelFeaturePlacement::GetRenderer()
{
  return this->Renderer;
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::SetProp(vtkProp3D* prop)
{
  if (prop != this->Prop)
  {
    this->Prop = prop;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkProp3D* vtkPeelFeaturePlacement::GetProp()
{
  return this->Prop;
}

//------------------------------------------------------------------------------
const char* vtkPeelFeaturePlacement::GetCenterModeAsString()
{
  return this->CenterMode == DistanceTransform ? "DistanceTransform" : "Extremes";
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::SetAutoUpdate(bool autoUpdate)
{
  if (this->Observer && this->Renderer)
  {
    this->Renderer->RemoveObserver(this->Observer);
  }
  this->Observer = 0;
  if (autoUpdate && this->Renderer)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetClientData(this);
    command->SetCallback(&vtkPeelFeaturePlacement::OnRenderStart);
    this->Observer = this->Renderer->AddObserver(vtkCommand::StartEvent, command);
  }
  if (autoUpdate != this->AutoUpdate)
  {
    this->AutoUpdate = autoUpdate;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::OnRenderStart(vtkObject*, unsigned long, void* self, void*)
{
  auto* placement = static_cast<vtkPeelFeaturePlacement*>(self);
  vtkRenderer* renderer = placement->Renderer;
  if (!renderer || !renderer->GetActiveCamera())
  {
    return;
  }
  // Only when the view or the inputs changed since the last placement.
  vtkMTimeType newest = std::max(placement->GetMTime(), renderer->GetActiveCamera()->GetMTime());
  newest = std::max(newest, placement->Feature->GetMTime());
  if (placement->SurfaceImage)
  {
    newest = std::max(newest, placement->SurfaceImage->GetMTime());
  }
  if (placement->Prop)
  {
    newest = std::max(newest, placement->Prop->GetMTime());
  }
  const int* size = renderer->GetSize();
  if (newest > placement->PlacedTime || size[0] != placement->PlacedSize[0] ||
    size[1] != placement->PlacedSize[1])
  {
    placement->Update();
    placement->PlacedTime = newest;
    placement->PlacedSize[0] = size[0];
    placement->PlacedSize[1] = size[1];
  }
}

//------------------------------------------------------------------------------
bool vtkPeelFeaturePlacement::UpdateFeatureGeometry()
{
  vtkImageData* field = this->Feature->GetField();
  if (!field)
  {
    return false;
  }
  if (this->GeometryTime >= this->Feature->GetMTime())
  {
    return true;
  }
  int dims[3];
  field->GetDimensions(dims);
  const auto* values =
    vtkUnsignedCharArray::SafeDownCast(field->GetPointData()->GetScalars())->GetPointer(0);
  int extent[6];
  this->Feature->GetFeatureExtent(extent);
  const int lo[3] = { extent[0], extent[2], extent[4] };
  const int hi[3] = { extent[1], extent[3], extent[5] };
  const double* origin = field->GetOrigin();
  const double* spacing = field->GetSpacing();
  for (int axis = 0; axis < 3; ++axis)
  {
    this->FeatureBounds[2 * axis] = origin[axis] + lo[axis] * spacing[axis];
    this->FeatureBounds[2 * axis + 1] = origin[axis] + hi[axis] * spacing[axis];
  }

  // The distance-transform centre: the feature voxel farthest from the
  // nearest voxel outside, on the feature's bounds grown by one voxel.
  vtkNew<vtkImageData> crop;
  crop->SetDimensions(hi[0] - lo[0] + 3, hi[1] - lo[1] + 3, hi[2] - lo[2] + 3);
  crop->SetSpacing(spacing[0], spacing[1], spacing[2]);
  crop->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  int cd[3];
  crop->GetDimensions(cd);
  auto* inside = static_cast<unsigned char*>(crop->GetScalarPointer());
  for (int k = 0; k < cd[2]; ++k)
  {
    for (int j = 0; j < cd[1]; ++j)
    {
      for (int i = 0; i < cd[0]; ++i)
      {
        const int x = lo[0] + i - 1, y = lo[1] + j - 1, z = lo[2] + k - 1;
        const bool in = x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2] &&
          values[x + static_cast<vtkIdType>(dims[0]) * (y + dims[1] * z)] < 128;
        inside[i + static_cast<vtkIdType>(cd[0]) * (j + cd[1] * k)] = in ? 1 : 0;
      }
    }
  }
  vtkNew<vtkImageEuclideanDistance> distance;
  distance->SetInputData(crop);
  distance->InitializeOn();
  distance->ConsiderAnisotropyOn();
  distance->Update();
  vtkDataArray* d = distance->GetOutput()->GetPointData()->GetScalars();
  vtkIdType best = 0;
  for (vtkIdType id = 1; id < d->GetNumberOfTuples(); ++id)
  {
    best = d->GetComponent(id, 0) > d->GetComponent(best, 0) ? id : best;
  }
  const int index[3] = { static_cast<int>(best % cd[0]), static_cast<int>((best / cd[0]) % cd[1]),
    static_cast<int>(best / (cd[0] * cd[1])) };
  glm::dvec4 centre(1.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    centre[axis] = origin[axis] + (lo[axis] + index[axis] - 1) * spacing[axis];
  }
  const glm::dvec4 inData = vtkPeelMatrix::GridToData(field) * centre;
  std::copy(&inData[0], &inData[0] + 3, this->DistanceCenter);
  this->GeometryTime = this->Feature->GetMTime();
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::GetFeatureBounds(double bounds[6])
{
  if (this->UpdateFeatureGeometry())
  {
    // FeatureBounds are in the field's grid space, data space without the
    // direction matrix.
    const double* b = this->FeatureBounds;
    const double none[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    std::copy(none, none + 6, bounds);
    vtkPeelMath::UniteMovedBox(vtkPeelMatrix::GridToData(this->Feature->GetField()),
      glm::dvec3(b[0], b[2], b[4]), glm::dvec3(b[1], b[3], b[5]), bounds);
    return;
  }
  const double empty[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  std::copy(empty, empty + 6, bounds);
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::GetDistanceTransformCenter(double center[3])
{
  this->UpdateFeatureGeometry();
  std::copy(this->DistanceCenter, this->DistanceCenter + 3, center);
}

//------------------------------------------------------------------------------
bool vtkPeelFeaturePlacement::Update()
{
  const auto start = std::chrono::steady_clock::now();
  vtkRenderer* renderer = this->Renderer;
  if (!this->Peel || !renderer || !renderer->GetActiveCamera())
  {
    return this->Refuse(true, "it needs a peel and a renderer with a camera");
  }
  const std::string problem = this->Feature->Check(nullptr);
  if (!problem.empty() || !this->UpdateFeatureGeometry())
  {
    return this->Refuse(true, problem);
  }
  vtkImageData* field = this->Feature->GetField();
  vtkImageData* surfaceImage = this->SurfaceImage ? this->SurfaceImage : this->GetFeatureMask();
  vtkDataArray* surfaceScalars = surfaceImage->GetPointData()->GetScalars();
  if (!surfaceScalars || surfaceScalars->GetNumberOfTuples() != surfaceImage->GetNumberOfPoints())
  {
    return this->Refuse(true, "the surface image has no usable point scalars");
  }
  double threshold = 0.5; // a label image: any non-zero label
  if (this->SurfaceImage)
  {
    threshold = this->SurfaceValue;
    if (std::isnan(threshold))
    {
      // What the prop draws: where its opacity first rises above 0.
      auto* volume = vtkVolume::SafeDownCast(this->Prop);
      vtkPiecewiseFunction* opacity =
        volume && volume->GetProperty() ? volume->GetProperty()->GetScalarOpacity(0) : nullptr;
      double node[4], previous = 0.0;
      for (int i = 0; opacity && i < opacity->GetSize(); ++i)
      {
        opacity->GetNodeValue(i, node);
        if (node[1] > 0.0)
        {
          threshold = i > 0 ? previous : node[0];
          break;
        }
        previous = node[0];
      }
    }
    if (std::isnan(threshold))
    {
      double range[2];
      surfaceScalars->GetRange(range, 0);
      threshold = 0.5 * (range[0] + range[1]);
    }
  }

  // data -> NDC and back. Rays are cast in the field's grid space (data
  // space without the direction matrix), where its voxels are read.
  vtkCamera* camera = renderer->GetActiveCamera();
  const glm::dmat4 dataToWorld =
    this->Prop ? vtkPeelMatrix::ToGlm(this->Prop->GetMatrix()) : glm::dmat4(1.0);
  const glm::dmat4 worldToNDC = vtkPeelMatrix::ToGlm(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
  const glm::dmat4 dataToNDC = worldToNDC * dataToWorld;
  const glm::dmat4 ndcToData = glm::inverse(dataToNDC);
  const glm::dmat4 gridToData = vtkPeelMatrix::GridToData(field);
  const glm::dmat4 gridToNDC = dataToNDC * gridToData;
  const glm::dmat4 ndcToGrid = glm::inverse(gridToNDC);

  // The feature's screen bounds (its voxel bounds grown by a voxel).
  const double* spacing = field->GetSpacing();
  const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });
  double grown[6];
  for (int i = 0; i < 6; ++i)
  {
    grown[i] = this->FeatureBounds[i] + (i % 2 ? voxel : -voxel);
  }
  glm::dvec2 lo(1.0), hi(-1.0);
  bool behind = false;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec3 p(
      grown[(corner & 1) ? 1 : 0], grown[(corner & 2) ? 3 : 2], grown[(corner & 4) ? 5 : 4]);
    const glm::dvec4 q = gridToNDC * glm::dvec4(p, 1.0);
    behind = behind || !(q.w > 0.0);
    const glm::dvec2 s = glm::dvec2(q) / q.w;
    lo = glm::min(lo, s);
    hi = glm::max(hi, s);
  }
  if (behind)
  {
    lo = glm::dvec2(-1.0);
    hi = glm::dvec2(1.0);
  }
  lo = glm::max(lo, glm::dvec2(-1.0));
  hi = glm::min(hi, glm::dvec2(1.0));
  if (!(lo.x < hi.x && lo.y < hi.y))
  {
    return this->Refuse(
      false, "the feature (label " + std::to_string(this->GetFeatureLabel()) + ") is not in view");
  }
  const int* size = renderer->GetSize();
  const int nx = std::max(
    2, std::min(this->RayResolution, static_cast<int>(std::ceil(0.5 * (hi.x - lo.x) * size[0]))));
  const int ny = std::max(
    2, std::min(this->RayResolution, static_cast<int>(std::ceil(0.5 * (hi.y - lo.y) * size[1]))));

  // Thesis Alg. 4: each ray stops at its first hit of the feature (the
  // signed field's zero, as the mapper draws it), and notes where it met
  // the outer surface before.
  FeatureDistance feature;
  feature.Field.SetGeometry(field);
  feature.Field.Data.Values =
    vtkUnsignedCharArray::SafeDownCast(field->GetPointData()->GetScalars())->GetPointer(0);
  Interpolator<ArrayComponent> surface;
  surface.SetGeometry(surfaceImage);
  surface.Data.Array = surfaceScalars;
  // The surface image's grid, and its box, seen from the field's grid.
  const glm::dmat4 gridToSurface =
    glm::inverse(vtkPeelMatrix::GridToData(surfaceImage)) * gridToData;
  double surfaceBounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  const glm::dvec3 first = surface.Origin +
    glm::dvec3(surface.Extent[0], surface.Extent[2], surface.Extent[4]) * surface.Spacing;
  const glm::dvec3 last = surface.Origin +
    glm::dvec3(surface.Extent[1], surface.Extent[3], surface.Extent[5]) * surface.Spacing;
  vtkPeelMath::UniteMovedBox(glm::inverse(gridToSurface), first, last, surfaceBounds);
  const double step = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  const bool labelSurface = this->SurfaceImage == nullptr;
  std::vector<std::vector<vtkPeelMath::ProjectionHit>> rows(ny);
  vtkSMPTools::For(0, ny,
    [&](vtkIdType begin, vtkIdType end)
    {
      auto inFeature = [&](const glm::dvec3& p) { return feature(p) < 0.0 ? 1.0 : 0.0; };
      auto atSurface = [&](const glm::dvec3& p)
      {
        double v;
        if (!surface(glm::dvec3(gridToSurface * glm::dvec4(p, 1.0)), v))
        {
          return 0.0;
        }
        return (labelSurface ? std::abs(v) >= threshold : v >= threshold) ? 1.0 : 0.0;
      };
      for (vtkIdType j = begin; j < end; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          const glm::dvec2 s(
            lo.x + (i + 0.5) * (hi.x - lo.x) / nx, lo.y + (j + 0.5) * (hi.y - lo.y) / ny);
          const glm::dvec3 a = Project(ndcToGrid, glm::dvec3(s, -1.0));
          const glm::dvec3 b = Project(ndcToGrid, glm::dvec3(s, 1.0));
          const double length = glm::length(b - a);
          const glm::dvec2 span = SegmentBox(a, b, grown);
          if (!(span.x <= span.y) || !(length > 0.0))
          {
            continue;
          }
          const double dt = step / length;
          const vtkPeelMath::RayHit hit =
            vtkPeelMath::FirstHit(a, b, span.x, span.y, dt, 0.5, inFeature);
          if (!hit.Hit)
          {
            continue;
          }
          vtkPeelMath::ProjectionHit h;
          h.Screen = s;
          h.Feature = a + hit.T * (b - a);
          h.Surface = h.Feature;
          const glm::dvec2 outer = SegmentBox(a, b, surfaceBounds);
          if (outer.x <= std::min(outer.y, hit.T))
          {
            const vtkPeelMath::RayHit top =
              vtkPeelMath::FirstHit(a, b, outer.x, std::min(outer.y, hit.T), dt, 0.5, atSurface);
            h.Surface = top.Hit ? a + top.T * (b - a) : h.Feature;
          }
          h.Feature = glm::dvec3(gridToData * glm::dvec4(h.Feature, 1.0));
          h.Surface = glm::dvec3(gridToData * glm::dvec4(h.Surface, 1.0));
          rows[j].push_back(h);
        }
      }
    });
  std::vector<vtkPeelMath::ProjectionHit> hits;
  for (const auto& row : rows)
  {
    hits.insert(hits.end(), row.begin(), row.end());
  }
  this->NumberOfRays = static_cast<vtkIdType>(nx) * ny;
  this->NumberOfFeatureHits = static_cast<vtkIdType>(hits.size());
  if (hits.empty())
  {
    return this->Refuse(
      false, "no ray met the feature (label " + std::to_string(this->GetFeatureLabel()) + ")");
  }

  // The frame: toward the eye, the camera's right, in data space.
  const glm::dmat4 worldToData = glm::inverse(dataToWorld);
  const double* position = camera->GetPosition();
  const double* dop = camera->GetDirectionOfProjection();
  const double* up = camera->GetViewUp();
  const glm::dvec3 eye =
    glm::dvec3(worldToData * glm::dvec4(position[0], position[1], position[2], 1.0));
  const glm::dvec3 towardEye =
    glm::normalize(glm::dvec3(worldToData * glm::dvec4(-dop[0], -dop[1], -dop[2], 0.0)));
  const glm::dvec3 right = glm::dvec3(worldToData *
    glm::dvec4(
      glm::cross(glm::dvec3(dop[0], dop[1], dop[2]), glm::dvec3(up[0], up[1], up[2])), 0.0));
  const bool parallel = camera->GetParallelProjection() != 0;
  auto toEye = [&](const glm::dvec3& c)
  {
    const glm::dvec3 d = eye - c;
    return (parallel || !(glm::length(d) > 0.0)) ? towardEye : glm::normalize(d);
  };
  // The margin: the requested voxels plus one ray spacing at the feature.
  const glm::dvec3 centre(gridToData *
    glm::dvec4(
      0.5 * (grown[0] + grown[1]), 0.5 * (grown[2] + grown[3]), 0.5 * (grown[4] + grown[5]), 1.0));
  const double depthNDC = Project(dataToNDC, centre).z;
  const glm::dvec3 o = Project(ndcToData, glm::dvec3(lo, depthNDC));
  const double raySpacing = std::max(
    glm::length(Project(ndcToData, glm::dvec3(lo.x + (hi.x - lo.x) / nx, lo.y, depthNDC)) - o),
    glm::length(Project(ndcToData, glm::dvec3(lo.x, lo.y + (hi.y - lo.y) / ny, depthNDC)) - o));
  const double margin = this->Margin * voxel + raySpacing;
  const glm::dvec3 distanceCentre(
    this->DistanceCenter[0], this->DistanceCenter[1], this->DistanceCenter[2]);
  const vtkPeelMath::PresentationPeel placed = vtkPeelMath::PlacePresentationPeel(
    hits, toEye, right, margin, this->CenterMode == DistanceTransform ? &distanceCentre : nullptr);
  for (int axis = 0; axis < 3; ++axis)
  {
    this->ExtremeCenter[axis] = placed.ExtremeCentre[axis];
  }
  if (!placed.Valid)
  {
    return this->Refuse(true, "no usable box for this view");
  }
  const double depth = std::max(placed.SurfaceHeight, 0.0);
  const glm::dvec3 surfacePoint = placed.Hinge + depth * placed.Z;
  this->Peel->SetOrientationModeToScreenAligned();
  this->Peel->SetHalfExtents(placed.HalfExtents.x, placed.HalfExtents.y, placed.HalfExtents.z);
  this->Peel->SetDepth(depth);
  this->Peel->SetSurfacePoint(surfacePoint.x, surfacePoint.y, surfacePoint.z);
  this->Peel->SetNormal(placed.Z.x, placed.Z.y, placed.Z.z);
  this->LastPlacementTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->LastProblem.clear();
  return true;
}

//------------------------------------------------------------------------------
bool vtkPeelFeaturePlacement::Refuse(bool error, const std::string& problem)
{
  // Said once until it changes or a placement succeeds: with AutoUpdate
  // the same problem would come back on every frame the camera moves.
  if (problem != this->LastProblem)
  {
    if (error)
    {
      vtkErrorMacro("Cannot place the peel: " << problem << ".");
    }
    else
    {
      vtkWarningMacro("The peel is left as it was: " << problem << ".");
    }
    this->LastProblem = problem;
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPeelFeaturePlacement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureMask: " << this->GetFeatureMask() << "\n";
  os << indent << "FeatureLabel: " << this->GetFeatureLabel() << "\n";
  os << indent << "SurfaceImage: " << this->SurfaceImage << "\n";
  os << indent << "SurfaceValue: " << this->SurfaceValue << "\n";
  os << indent << "Peel: " << this->Peel << "\n";
  os << indent << "Renderer: " << this->Renderer.Get() << "\n";
  os << indent << "Prop: " << this->Prop.Get() << "\n";
  os << indent << "CenterMode: " << this->GetCenterModeAsString() << "\n";
  os << indent << "RayResolution: " << this->RayResolution << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "AutoUpdate: " << (this->AutoUpdate ? "On" : "Off") << "\n";
  os << indent << "LastPlacementTime: " << this->LastPlacementTime << "\n";
  os << indent << "NumberOfFeatureHits: " << this->NumberOfFeatureHits << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
}
