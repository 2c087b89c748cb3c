#include "vtkPeelPicker.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPeel.h"
#include "vtkPeelCameraOrientation.h"
#include "vtkPeelComponentRule.h"
#include "vtkPeelFeatureField.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelInputCheck.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelPickMath.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPeelStack.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPeelPicker);

namespace
{
bool IsFinite(const double p[3])
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Why VTK's volume picker cannot sample the image (it reads scalars past
// their end, or divides by the spacing), or an empty string.
// A pick found in grid space, as the picker's data-space position and
// normal (normals go through the inverse transpose of the direction).
void SetMapperPick(const glm::dmat4& gridToData, const glm::dvec3& point, const glm::dvec3& normal,
  double position[3], double mapperNormal[3])
{
  const glm::dvec3 p(gridToData * glm::dvec4(point, 1.0));
  glm::dvec3 n = glm::transpose(glm::inverse(glm::dmat3(gridToData))) * normal;
  const double length = glm::length(n);
  n = length > 0.0 ? n / length : normal;
  for (int axis = 0; axis < 3; ++axis)
  {
    position[axis] = p[axis];
    mapperNormal[axis] = n[axis];
  }
}

std::string UnusableImage(vtkImageData* data)
{
  int dims[3];
  data->GetDimensions(dims);
  if (data->GetNumberOfPoints() < 1 || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    return "the volume's image is empty";
  }
  vtkDataArray* scalars = data->GetPointData()->GetScalars();
  if (!scalars)
  {
    return data->GetCellData()->GetScalars()
      ? "the volume's image has cell scalars, not point scalars"
      : "the volume's image has no point scalars";
  }
  if (scalars->GetNumberOfComponents() < 1 ||
    scalars->GetNumberOfTuples() < data->GetNumberOfPoints())
  {
    return "the volume's image has fewer scalar values (" +
      std::to_string(scalars->GetNumberOfTuples()) + ") than points (" +
      std::to_string(data->GetNumberOfPoints()) + ")";
  }
  const double* spacing = data->GetSpacing();
  const double* origin = data->GetOrigin();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!std::isfinite(spacing[axis]) || spacing[axis] == 0.0 || !std::isfinite(origin[axis]))
    {
      return "the volume's image has a zero or non-finite spacing or origin";
    }
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
vtkPeelPicker::vtkPeelPicker()
  : SampleFraction(0.25)
  , PeelPicked(false)
{
}

//------------------------------------------------------------------------------
vtkPeelPicker::~vtkPeelPicker() = default;

//------------------------------------------------------------------------------
void vtkPeelPicker::ReportProblem(const std::string& problem)
{
  // Said once until it changes: a widget picks on every click and move.
  if (problem != this->LastProblem)
  {
    this->LastProblem = problem;
    vtkErrorMacro("No pick: " << problem << ".");
  }
}

//------------------------------------------------------------------------------
int vtkPeelPicker::Pick3DInternal(vtkRenderer* ren, double p1World[4], double p2World[4])
{
  bool finite = true;
  for (int i = 0; i < 4; ++i)
  {
    finite = finite && std::isfinite(p1World[i]) && std::isfinite(p2World[i]);
  }
  if (!finite)
  {
    this->ReportProblem("the pick ray is not finite (check the camera)");
    return 0;
  }
  // VTK's picker crashes on a prop whose matrix is not finite.
  vtkPropCollection* props =
    this->PickFromList ? this->GetPickList() : (ren ? ren->GetViewProps() : nullptr);
  vtkCollectionSimpleIterator it;
  if (props)
  {
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      auto* prop3D = vtkProp3D::SafeDownCast(prop);
      if (!prop3D || !prop3D->GetPickable() || !prop3D->GetVisibility())
      {
        continue;
      }
      const double* m = prop3D->GetMatrix()->GetData();
      if (!std::all_of(m, m + 16, [](double v) { return std::isfinite(v); }))
      {
        this->ReportProblem(std::string("a pickable ") + prop3D->GetClassName() +
          "'s matrix is not finite (check its position, scale, orientation and user matrix)");
        return 0;
      }
    }
  }
  return this->Superclass::Pick3DInternal(ren, p1World, p2World);
}

//------------------------------------------------------------------------------
void vtkPeelPicker::ResetPickInfo()
{
  this->Superclass::ResetPickInfo();
  this->PeelPicked = false;
}

//------------------------------------------------------------------------------
double vtkPeelPicker::IntersectVolumeWithLine(const double p1[3], const double p2[3], double t1,
  double t2, vtkProp3D* prop, vtkAbstractVolumeMapper* mapper)
{
  auto* peelMapper = vtkPeelVolumeMapper::SafeDownCast(mapper);
  auto* data = vtkImageData::SafeDownCast(mapper->GetDataSetInput());
  // VTK's picker crashes (vtkCellPicker::ComputeVolumeOpacity) on the images
  // and rays it cannot sample, so they are decided here, for every mapper.
  if (!IsFinite(p1) || !IsFinite(p2) || !std::isfinite(t1) || !std::isfinite(t2))
  {
    this->ReportProblem("the pick ray is not finite (check the camera and the prop's matrix)");
    return VTK_DOUBLE_MAX;
  }
  if (data)
  {
    const std::string problem = UnusableImage(data);
    if (!problem.empty())
    {
      this->ReportProblem(problem);
      return VTK_DOUBLE_MAX;
    }
  }
  this->LastProblem.clear();
  vtkDataArray* scalars = data ? data->GetPointData()->GetScalars() : nullptr;
  // A peel shared with another mapper holds the matrix of whichever window
  // rendered last; the pick is for this renderer's view.
  if (peelMapper && peelMapper->GetPeelEnabled() && this->Renderer)
  {
    for (int i = 0; i < peelMapper->GetNumberOfPeels(); ++i)
    {
      vtkPeelCameraOrientation::OrientPeel(peelMapper->GetPeel(i), this->Renderer, prop);
    }
  }
  // The peels as the mapper draws them (those without a usable matrix or
  // template are left out there too).
  const std::vector<vtkPeelMath::PeelStage> stages =
    peelMapper ? peelMapper->GetPeels()->GetStages() : std::vector<vtkPeelMath::PeelStage>();
  // Under maximum intensity projection the pick is where the drawn ray's
  // maximum is, with a peel or without: the peel mapper draws both.
  const bool maximum =
    peelMapper && peelMapper->GetBlendMode() == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  // What the mapper draws without the peel (vtkPeelInputCheck::PeelProblem)
  // is picked without it.
  auto* drawn = vtkVolume::SafeDownCast(prop);
  const bool peeled = peelMapper && peelMapper->GetPeelEnabled() && !stages.empty() && drawn &&
    vtkPeelInputCheck::PeelProblem(peelMapper, drawn).empty();
  // Values are read in the image's grid space (origin + index * spacing);
  // p1, p2, the pick and the peels are in data space, which an image's
  // direction matrix turns about the origin. A parameter along the ray is
  // the same in both.
  const glm::dmat4 gridToData = data ? vtkPeelMatrix::GridToData(data) : glm::dmat4(1.0);
  const glm::dmat4 dataToGrid = glm::inverse(gridToData);
  const glm::dvec3 a(dataToGrid * glm::dvec4(p1[0], p1[1], p1[2], 1.0));
  const glm::dvec3 b(dataToGrid * glm::dvec4(p2[0], p2[1], p2[2], 1.0));
  const int components = scalars ? scalars->GetNumberOfComponents() : 0;
  if (!peelMapper || !(peeled || (maximum && components == 1)) || components < 1 ||
    components > 4 || scalars->GetNumberOfTuples() != data->GetNumberOfPoints())
  {
    // Not drawn with a peel: the stock picker's rules. It reads the grid as
    // if it had no direction, and turns its gradient normals by it: only the
    // position is taken to data space.
    const double g1[3] = { a.x, a.y, a.z }, g2[3] = { b.x, b.y, b.z };
    const double t = this->Superclass::IntersectVolumeWithLine(g1, g2, t1, t2, prop, mapper);
    if (t < this->GlobalTMin)
    {
      const glm::dvec4 p = gridToData *
        glm::dvec4(this->MapperPosition[0], this->MapperPosition[1], this->MapperPosition[2], 1.0);
      std::copy(&p[0], &p[0] + 3, this->MapperPosition);
    }
    return t;
  }
  auto* volumeProp = vtkVolume::SafeDownCast(prop);
  vtkVolumeProperty* property = volumeProp ? volumeProp->GetProperty() : nullptr;
  vtkPiecewiseFunction* opacity = property ? property->GetScalarOpacity(0) : nullptr;
  vtkPiecewiseFunction* peeledOpacity =
    peelMapper->GetPeeledScalarOpacity() ? peelMapper->GetPeeledScalarOpacity() : opacity;
  if (!opacity)
  {
    return VTK_DOUBLE_MAX;
  }

  // The rays of the renderer cover the volume's box and the templates', in
  // grid space.
  const std::vector<vtkPeelMath::PeelStage> gridStages =
    vtkPeelMath::StagesInFrame(stages, dataToGrid);
  vtkPeelImageInterpolator::Interpolator<vtkPeelImageInterpolator::ArrayComponent> volume;
  volume.Data.Array = scalars;
  volume.SetGeometry(data);
  const glm::dvec3 origin = volume.Origin, spacing = volume.Spacing;
  double bounds[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double lo = origin[axis] + volume.Extent[2 * axis] * spacing[axis];
    const double hi = origin[axis] + volume.Extent[2 * axis + 1] * spacing[axis];
    bounds[2 * axis] = std::min(lo, hi);
    bounds[2 * axis + 1] = std::max(lo, hi);
  }
  for (const vtkPeelMath::PeelStage& stage : gridStages)
  {
    vtkPeelMath::UniteMovedBox(stage.TemplateToData, glm::dvec3(-1.0), glm::dvec3(1.0), bounds);
  }
  if (!vtkPeelMath::ClipToBox(a, b, bounds, t1, t2))
  {
    return VTK_DOUBLE_MAX;
  }

  // f'(p) with the renderer's rules.
  const double empty =
    std::isnan(peelMapper->GetEmptyValue()) ? scalars->GetRange(0)[0] : peelMapper->GetEmptyValue();
  const bool smooth = peelMapper->GetSmoothRegions() ||
    peelMapper->GetSamplingMode() == vtkPeelVolumeMapper::Analytic;
  auto visible = [&](double v) { return peeledOpacity->GetValue(v) > 0.0; };
  // Aligned with the feature as the mapper draws it, where it can.
  vtkPeelFeatureField* field = peelMapper->GetFeatureField();
  const bool aligned =
    peelMapper->GetAlignment() == vtkPeelFeatureField::Feature && field->Check(data).empty();
  vtkPeelImageInterpolator::FeatureDistance feature;
  if (aligned)
  {
    vtkImageData* f = field->GetField();
    feature.Field.SetGeometry(f);
    feature.Field.Data.Values =
      vtkUnsignedCharArray::SafeDownCast(f->GetPointData()->GetScalars())->GetPointer(0);
  }
  // Several components (drawn in composite blending only): the rules read
  // each tuple's opacity as the renderer composites it, every component at
  // the same source.
  vtkPeelComponentRule rule;
  rule.Count = components;
  rule.Independent = property->GetIndependentComponents() != 0;
  std::vector<decltype(volume)> tuple(components > 1 ? components : 0, volume);
  for (int c = 0; c < static_cast<int>(tuple.size()); ++c)
  {
    tuple[c].Data.Component = c;
    rule.Opacity[c] = c == 0 || rule.Independent ? property->GetScalarOpacity(c) : nullptr;
    rule.Weight[c] = property->GetComponentWeight(c);
  }
  auto tupleOpacity = [&](const glm::dvec3& p, double& v)
  {
    double values[4];
    for (int c = 0; c < components; ++c)
    {
      if (!tuple[c](p, values[c]))
      {
        return false;
      }
    }
    v = rule.OpacityOf(values);
    return true;
  };
  auto shows = [](double v) { return v > 0.0; };
  auto sampleWith = [&](const auto& fetch, const auto& rule3, const glm::dvec3& p,
                      vtkPeelMath::SampleSource& source)
  {
    const int count = peeled ? static_cast<int>(gridStages.size()) : 0;
    return aligned ? vtkPeelMath::SamplePeeledStack(
                       p, gridStages.data(), count, empty, fetch, rule3, &source, smooth, feature)
                   : vtkPeelMath::SamplePeeledStack(
                       p, gridStages.data(), count, empty, fetch, rule3, &source, smooth);
  };
  auto sample = [&](const glm::dvec3& p, vtkPeelMath::SampleSource& source)
  { return sampleWith(volume, visible, p, source); };
  auto sampleOpacity = [&](const glm::dvec3& p)
  {
    vtkPeelMath::SampleSource source;
    if (components > 1)
    {
      const double v = sampleWith(tupleOpacity, shows, p, source);
      return source == vtkPeelMath::SampleSource::Empty ? 0.0 : v;
    }
    const double v = sample(p, source);
    if (source == vtkPeelMath::SampleSource::Empty)
    {
      return 0.0;
    }
    return (source == vtkPeelMath::SampleSource::Displaced ? peeledOpacity : opacity)->GetValue(v);
  };

  const double length = glm::length(b - a);
  const double step = this->SampleFraction *
    std::min({ std::abs(spacing.x), std::abs(spacing.y), std::abs(spacing.z) });
  if (!(length > 0.0) || !(step > 0.0))
  {
    return VTK_DOUBLE_MAX;
  }
  auto sampleTakesPart = [&](const glm::dvec3& p, double& v)
  {
    vtkPeelMath::SampleSource source;
    v = sample(p, source);
    return source != vtkPeelMath::SampleSource::Empty;
  };
  const vtkPeelMath::RayHit hit = maximum
    ? vtkPeelMath::MaximumAlong(a, b, t1, t2, step / length, sampleTakesPart)
    : vtkPeelMath::FirstHit(
        a, b, t1, t2, step / length, this->VolumeOpacityIsovalue, sampleOpacity);
  if (!hit.Hit || !(hit.T < this->GlobalTMin))
  {
    return VTK_DOUBLE_MAX;
  }

  this->ResetPickInfo();
  this->PeelPicked = true;
  this->Mapper = mapper;
  this->DataSet = data;
  const glm::dvec3 x = a + hit.T * (b - a);
  const glm::dvec3 index = (x - origin) / spacing;
  const double structured[3] = { index.x, index.y, index.z };
  this->SetImageDataPickInfo(structured, volume.Extent);
  // The outward normal of the peeled function; facing the eye where it has
  // no gradient.
  glm::dvec3 normal = glm::normalize(a - b);
  auto sampleValue = [&](const glm::dvec3& p)
  {
    vtkPeelMath::SampleSource source;
    return sample(p, source);
  };
  vtkPeelMath::OutwardNormal(x, glm::abs(volume.Spacing), sampleValue, normal);
  SetMapperPick(gridToData, x, normal, this->MapperPosition, this->MapperNormal);
  return hit.T;
}

//------------------------------------------------------------------------------
bool vtkPeelPicker::GetPickInDataCoordinates(double point[3], double normal[3])
{
  vtkProp3D* prop = this->GetProp3D();
  if (!prop)
  {
    return false;
  }
  vtkMatrix4x4* toWorld = prop->GetMatrix();
  vtkNew<vtkMatrix4x4> toData;
  vtkMatrix4x4::Invert(toWorld, toData);
  const double* p = this->GetPickPosition();
  const double* n = this->GetPickNormal();
  const double world[4] = { p[0], p[1], p[2], 1.0 };
  double data[4];
  toData->MultiplyPoint(world, data);
  double direction[3];
  for (int r = 0; r < 3; ++r)
  {
    direction[r] = toWorld->GetElement(0, r) * n[0] + toWorld->GetElement(1, r) * n[1] +
      toWorld->GetElement(2, r) * n[2];
  }
  if (!(vtkMath::Normalize(direction) > 0.0) ||
    !std::isfinite(direction[0] + direction[1] + direction[2]) || !std::isfinite(data[3]) ||
    data[3] == 0.0)
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    const double value = data[i] / data[3];
    if (!std::isfinite(value))
    {
      return false;
    }
    point[i] = value;
  }
  std::copy(direction, direction + 3, normal);
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelPicker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleFraction: " << this->SampleFraction << "\n";
  os << indent << "PeelPicked: " << (this->PeelPicked ? "true" : "false") << "\n";
}
