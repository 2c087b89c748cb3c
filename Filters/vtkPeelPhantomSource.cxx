#include "vtkPeelPhantomSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPeelPhantomSource);

namespace
{
// Outer boundaries (normalised radius) of the layers, outermost first, and
// the plateau density inside each.
constexpr int NumberOfLayers = 5;
constexpr double LayerRadius[NumberOfLayers] = { 1.0, 0.94, 0.84, 0.72, 0.62 };
constexpr int LayerLabel[NumberOfLayers] = { vtkPeelPhantomSource::Skin, vtkPeelPhantomSource::Fat,
  vtkPeelPhantomSource::Muscle, vtkPeelPhantomSource::Bone, vtkPeelPhantomSource::Interior };
constexpr double LabelDensity[7] = { 0.0, 180.0, 70.0, 120.0, 250.0, 90.0, 200.0 };
const glm::dvec3 FeatureCenter(0.26, 0.1, 0.08);
constexpr double FeatureRadius = 0.22;

// 1 inside a surface, 0 outside, a C1 smooth step of the given width across
// it; 0.5 exactly on the surface. distance is the signed physical distance
// (negative inside).
double InsideWeight(double distance, double width)
{
  if (width <= 0.0)
  {
    return distance < 0.0 ? 1.0 : (distance > 0.0 ? 0.0 : 0.5);
  }
  const double t = std::min(std::max(0.5 - distance / width, 0.0), 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The phantom for one set of parameters, evaluated at physical points.
struct PhantomGeometry
{
  glm::dvec3 Center;
  glm::dvec3 SemiAxes;
  double Width;

  // Normalised position q = (p - c) / a.
  glm::dvec3 Normalise(const glm::dvec3& p) const { return (p - this->Center) / this->SemiAxes; }

  // First-order signed physical distance from the level set |q - q0| = radius.
  double Distance(const glm::dvec3& q, const glm::dvec3& q0, double radius) const
  {
    const glm::dvec3 d = q - q0;
    const double r = glm::length(d);
    if (r <= 0.0)
    {
      // At the centre the level set is the farthest away; any large
      // negative distance gives "inside".
      return -radius * std::min(this->SemiAxes.x, std::min(this->SemiAxes.y, this->SemiAxes.z));
    }
    // |grad r| = |d / a| / r in physical units.
    const double gradient = glm::length(d / this->SemiAxes) / r;
    return (r - radius) / gradient;
  }

  double Density(const glm::dvec3& p) const
  {
    const glm::dvec3 q = this->Normalise(p);
    double value = 0.0;
    double outside = LabelDensity[vtkPeelPhantomSource::Background];
    for (int layer = 0; layer < NumberOfLayers; ++layer)
    {
      const double inside = LabelDensity[LayerLabel[layer]];
      value += (inside - outside) *
        InsideWeight(this->Distance(q, glm::dvec3(0.0), LayerRadius[layer]), this->Width);
      outside = inside;
    }
    value += (LabelDensity[vtkPeelPhantomSource::Feature] - outside) *
      InsideWeight(this->Distance(q, FeatureCenter, FeatureRadius), this->Width);
    return value;
  }

  int Label(const glm::dvec3& p) const
  {
    const glm::dvec3 q = this->Normalise(p);
    if (glm::length(q - FeatureCenter) <= FeatureRadius)
    {
      return vtkPeelPhantomSource::Feature;
    }
    const double r = glm::length(q);
    int label = vtkPeelPhantomSource::Background;
    for (int layer = 0; layer < NumberOfLayers && r <= LayerRadius[layer]; ++layer)
    {
      label = LayerLabel[layer];
    }
    return label;
  }
};

// Fills one output (density or labels) row by row over its extent.
template <bool Labels>
struct PhantomFiller
{
  const PhantomGeometry* Geometry;
  unsigned char* Data;
  int Extent[6];
  double Origin[3];
  double Spacing[3];

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const int j = this->Extent[2] + static_cast<int>(row % ny);
      const int k = this->Extent[4] + static_cast<int>(row / ny);
      unsigned char* out = this->Data + row * nx;
      for (int i = this->Extent[0]; i <= this->Extent[1]; ++i, ++out)
      {
        const glm::dvec3 p(this->Origin[0] + i * this->Spacing[0],
          this->Origin[1] + j * this->Spacing[1], this->Origin[2] + k * this->Spacing[2]);
        if (Labels)
        {
          *out = static_cast<unsigned char>(this->Geometry->Label(p));
        }
        else
        {
          const double v = std::round(this->Geometry->Density(p));
          *out = static_cast<unsigned char>(std::min(std::max(v, 0.0), 255.0));
        }
      }
    }
  }
};

PhantomGeometry MakeGeometry(
  const int dims[3], const double spacing[3], const double origin[3], const double rel[3], double w)
{
  PhantomGeometry g;
  for (int axis = 0; axis < 3; ++axis)
  {
    // A one-voxel axis still has the voxel's own thickness as its size.
    const double half = std::max((dims[axis] - 1) * spacing[axis], spacing[axis]) / 2.0;
    g.Center[axis] = origin[axis] + (dims[axis] - 1) * spacing[axis] / 2.0;
    g.SemiAxes[axis] = rel[axis] * half;
  }
  g.Width = w;
  return g;
}

template <bool Labels>
void FillOutput(vtkImageData* image, const PhantomGeometry& geometry, const char* name)
{
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName(name);
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  image->GetPointData()->SetScalars(values);

  PhantomFiller<Labels> filler;
  filler.Geometry = &geometry;
  filler.Data = values->GetPointer(0);
  image->GetExtent(filler.Extent);
  image->GetOrigin(filler.Origin);
  image->GetSpacing(filler.Spacing);
  const vtkIdType rows = static_cast<vtkIdType>(filler.Extent[3] - filler.Extent[2] + 1) *
    (filler.Extent[5] - filler.Extent[4] + 1);
  if (image->GetNumberOfPoints() > 0)
  {
    vtkSMPTools::For(0, rows, filler);
  }
}
}

//------------------------------------------------------------------------------
vtkPeelPhantomSource::vtkPeelPhantomSource()
  : Dimensions{ 128, 128, 128 }
  , Spacing{ 1.0, 1.0, 1.0 }
  , Origin{ 0.0, 0.0, 0.0 }
  , RelativeRadii{ 0.9, 0.8, 0.85 }
  , SmoothWidth(1.5)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
void vtkPeelPhantomSource::SetDimensions(int nx, int ny, int nz)
{
  const int d[3] = { std::min(std::max(nx, 1), 4096), std::min(std::max(ny, 1), 4096),
    std::min(std::max(nz, 1), 4096) };
  if (!std::equal(d, d + 3, this->Dimensions))
  {
    std::copy(d, d + 3, this->Dimensions);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelPhantomSource::SetSpacing(double sx, double sy, double sz)
{
  const double s[3] = { sx, sy, sz };
  for (double v : s)
  {
    if (!(v > 0.0) || !std::isfinite(v))
    {
      vtkErrorMacro("Spacing must be positive and finite; got (" << sx << ", " << sy << ", " << sz
                                                                 << "). Keeping the old spacing.");
      return;
    }
  }
  if (!std::equal(s, s + 3, this->Spacing))
  {
    std::copy(s, s + 3, this->Spacing);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelPhantomSource::SetRelativeRadii(double rx, double ry, double rz)
{
  const double r[3] = { std::min(std::max(rx, 0.01), 1.0), std::min(std::max(ry, 0.01), 1.0),
    std::min(std::max(rz, 0.01), 1.0) };
  if (!std::equal(r, r + 3, this->RelativeRadii))
  {
    std::copy(r, r + 3, this->RelativeRadii);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelPhantomSource::GetOuterEllipsoid(double center[3], double semiAxes[3])
{
  const PhantomGeometry g = MakeGeometry(
    this->Dimensions, this->Spacing, this->Origin, this->RelativeRadii, this->SmoothWidth);
  for (int axis = 0; axis < 3; ++axis)
  {
    center[axis] = g.Center[axis];
    semiAxes[axis] = g.SemiAxes[axis];
  }
}

//------------------------------------------------------------------------------
double vtkPeelPhantomSource::GetLayerRadius(int label)
{
  for (int layer = 0; layer < NumberOfLayers; ++layer)
  {
    if (LayerLabel[layer] == label)
    {
      return LayerRadius[layer];
    }
  }
  return label == Feature ? FeatureRadius : 0.0;
}

//------------------------------------------------------------------------------
void vtkPeelPhantomSource::GetFeatureSphere(double center[3], double* radius)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    center[axis] = FeatureCenter[axis];
  }
  *radius = FeatureRadius;
}

//------------------------------------------------------------------------------
double vtkPeelPhantomSource::GetLabelDensity(int label)
{
  return (label >= Background && label <= Feature) ? LabelDensity[label] : 0.0;
}

//------------------------------------------------------------------------------
double vtkPeelPhantomSource::EvaluateDensity(const double p[3])
{
  return MakeGeometry(
    this->Dimensions, this->Spacing, this->Origin, this->RelativeRadii, this->SmoothWidth)
    .Density(glm::dvec3(p[0], p[1], p[2]));
}

//------------------------------------------------------------------------------
int vtkPeelPhantomSource::EvaluateLabel(const double p[3])
{
  return MakeGeometry(
    this->Dimensions, this->Spacing, this->Origin, this->RelativeRadii, this->SmoothWidth)
    .Label(glm::dvec3(p[0], p[1], p[2]));
}

//------------------------------------------------------------------------------
int vtkPeelPhantomSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    outInfo->Set(vtkDataObject::ORIGIN(), this->Origin, 3);
    outInfo->Set(vtkDataObject::SPACING(), this->Spacing, 3);
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
    // Pieces (ParaView's ranks) are computed as sub-extents.
    outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkPeelPhantomSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const PhantomGeometry geometry = MakeGeometry(
    this->Dimensions, this->Spacing, this->Origin, this->RelativeRadii, this->SmoothWidth);
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    vtkImageData* image = vtkImageData::GetData(outInfo);
    int extent[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
    image->SetExtent(extent);
    image->SetOrigin(this->Origin);
    image->SetSpacing(this->Spacing);
    if (port == 0)
    {
      FillOutput<false>(image, geometry, "Density");
    }
    else
    {
      FillOutput<true>(image, geometry, "Labels");
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPeelPhantomSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: (" << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << ")\n";
  os << indent << "Spacing: (" << this->Spacing[0] << ", " << this->Spacing[1] << ", "
     << this->Spacing[2] << ")\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "RelativeRadii: (" << this->RelativeRadii[0] << ", " << this->RelativeRadii[1]
     << ", " << this->RelativeRadii[2] << ")\n";
  os << indent << "SmoothWidth: " << this->SmoothWidth << "\n";
}
