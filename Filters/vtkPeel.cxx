#include "vtkPeel.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPeelMath.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelTemplateSource.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPeel);

namespace
{
using vtkPeelMatrix::FromGlm;
using vtkPeelMatrix::ToGlm;
bool AllFinite(double x, double y, double z)
{
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

// Finite and within the range the shader's float matrices can hold.
bool InRange(double v)
{
  return std::abs(v) <= vtkPeel::GetMaximumCoordinate();
}

bool AllInRange(double x, double y, double z)
{
  return InRange(x) && InRange(y) && InRange(z);
}
}

//------------------------------------------------------------------------------
vtkPeel::vtkPeel()
  : SurfacePoint{ 0.0, 0.0, 0.0 }
  , Normal{ 0.0, 0.0, 1.0 }
  , HalfExtents{ 10.0, 10.0, 10.0 }
  , Depth(5.0)
  , OrientationMode(ViewDependent)
  , BoxPosition{ 0.0, 0.0, 0.0 }
  , BoxRotation{ 0.0, 0.0, 0.0 }
  , BoxScale{ 1.0, 1.0, 1.0 }
  , PreviousXAxis{ 0.0, 0.0, 0.0 }
{
}

//------------------------------------------------------------------------------
vtkPeel::~vtkPeel() = default;

//------------------------------------------------------------------------------
void vtkPeel::SetAngle(double degrees)
{
  if (!std::isfinite(degrees))
  {
    vtkErrorMacro(
      "The peel angle must be a finite number of degrees in [0, 180]; got " << degrees << ".");
    return;
  }
  const vtkMTimeType before = this->TemplateSource->GetMTime();
  this->TemplateSource->SetAngle(degrees);
  if (this->TemplateSource->GetMTime() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkPeel::GetAngle()
{
  return this->TemplateSource->GetAngle();
}

//------------------------------------------------------------------------------
void vtkPeel::SetTemplateResolution(int rx, int ry, int rz)
{
  const vtkMTimeType before = this->TemplateSource->GetMTime();
  this->TemplateSource->SetResolution(rx, ry, rz);
  if (this->TemplateSource->GetMTime() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int* vtkPeel::GetTemplateResolution()
{
  return this->TemplateSource->GetResolution();
}

//------------------------------------------------------------------------------
void vtkPeel::SetThesisRegions(bool thesis)
{
  if (thesis != this->TemplateSource->GetThesisRegions())
  {
    this->TemplateSource->SetThesisRegions(thesis);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkPeel::GetThesisRegions()
{
  return this->TemplateSource->GetThesisRegions();
}

//------------------------------------------------------------------------------
void vtkPeel::SetTemplateType(int type)
{
  const vtkMTimeType before = this->TemplateSource->GetMTime();
  this->TemplateSource->SetTemplateType(type);
  if (this->TemplateSource->GetMTime() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPeel::GetTemplateType()
{
  return this->TemplateSource->GetTemplateType();
}

//------------------------------------------------------------------------------
void vtkPeel::SetCurlFraction(double fraction)
{
  const vtkMTimeType before = this->TemplateSource->GetMTime();
  this->TemplateSource->SetCurlFraction(fraction);
  if (this->TemplateSource->GetMTime() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkPeel::GetCurlFraction()
{
  return this->TemplateSource->GetCurlFraction();
}

//------------------------------------------------------------------------------
void vtkPeel::SetSurfacePoint(double x, double y, double z)
{
  if (!AllInRange(x, y, z))
  {
    vtkErrorMacro("The surface point must be finite and within +-"
      << GetMaximumCoordinate() << "; got (" << x << ", " << y << ", " << z << ").");
    return;
  }
  if (x != this->SurfacePoint[0] || y != this->SurfacePoint[1] || z != this->SurfacePoint[2])
  {
    this->SurfacePoint[0] = x;
    this->SurfacePoint[1] = y;
    this->SurfacePoint[2] = z;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeel::SetNormal(double x, double y, double z)
{
  double n[3] = { x, y, z };
  double length = std::sqrt(x * x + y * y + z * z);
  if (AllFinite(x, y, z) && !(length > 0.0 && std::isfinite(length)))
  {
    // Finite but so small or so large that the squares under- or
    // overflow: the direction is still defined, scaled by its largest entry.
    const double scale = std::max({ std::abs(x), std::abs(y), std::abs(z) });
    for (double& v : n)
    {
      v = scale > 0.0 ? v / scale : v;
    }
    length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  if (!AllFinite(x, y, z) || !(length > 0.0) || !std::isfinite(length))
  {
    vtkErrorMacro(
      "The normal must be finite and non-zero; got (" << x << ", " << y << ", " << z << ").");
    return;
  }
  for (double& v : n)
  {
    v /= length;
  }
  if (!std::equal(n, n + 3, this->Normal))
  {
    std::copy(n, n + 3, this->Normal);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeel::SetHalfExtents(double sx, double sy, double sz)
{
  if (!AllInRange(sx, sy, sz) || !(sx > 0.0) || !(sy > 0.0) || !(sz > 0.0))
  {
    vtkErrorMacro("Half extents must be positive and at most "
      << GetMaximumCoordinate() << "; got (" << sx << ", " << sy << ", " << sz << ").");
    return;
  }
  if (sx != this->HalfExtents[0] || sy != this->HalfExtents[1] || sz != this->HalfExtents[2])
  {
    this->HalfExtents[0] = sx;
    this->HalfExtents[1] = sy;
    this->HalfExtents[2] = sz;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeel::SetDepth(double depth)
{
  if (!InRange(depth))
  {
    vtkErrorMacro("The depth must be finite and within +-" << GetMaximumCoordinate() << "; got "
                                                           << depth << ".");
    return;
  }
  if (depth != this->Depth)
  {
    this->Depth = depth;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkPeel::GetOrientationModeAsString()
{
  switch (this->OrientationMode)
  {
    case Fixed:
      return "Fixed";
    case ScreenAligned:
      return "ScreenAligned";
    default:
      return "ViewDependent";
  }
}

//------------------------------------------------------------------------------
void vtkPeel::SetTemplateMatrix(vtkMatrix4x4* matrix)
{
  if (!matrix)
  {
    vtkErrorMacro("SetTemplateMatrix needs a matrix; got nullptr.");
    return;
  }
  if (!vtkPeelMath::IsAffine(ToGlm(matrix)))
  {
    vtkErrorMacro("The template matrix must be affine (last row 0 0 0 1); it was rejected.");
    return;
  }
  if (!vtkPeelMath::IsUsableTemplateMatrix(ToGlm(matrix)))
  {
    vtkErrorMacro("The template matrix must be finite and invertible; it was rejected.");
    return;
  }
  for (int i = 0; i < 12; ++i)
  {
    if (!InRange(matrix->GetElement(i / 4, i % 4)))
    {
      vtkErrorMacro("The template matrix's entries must be within +-" << GetMaximumCoordinate()
                                                                      << "; it was rejected.");
      return;
    }
  }
  this->FixedMatrix->DeepCopy(matrix);
  if (this->OrientationMode == Fixed)
  {
    this->CurrentMatrix->DeepCopy(matrix);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPeel::SetBoxPosition(double x, double y, double z)
{
  this->BoxPosition[0] = x;
  this->BoxPosition[1] = y;
  this->BoxPosition[2] = z;
  this->ApplyBox();
}

//------------------------------------------------------------------------------
void vtkPeel::SetBoxRotation(double x, double y, double z)
{
  this->BoxRotation[0] = x;
  this->BoxRotation[1] = y;
  this->BoxRotation[2] = z;
  this->ApplyBox();
}

//------------------------------------------------------------------------------
void vtkPeel::SetBoxScale(double x, double y, double z)
{
  this->BoxScale[0] = x;
  this->BoxScale[1] = y;
  this->BoxScale[2] = z;
  this->ApplyBox();
}

//------------------------------------------------------------------------------
void vtkPeel::ApplyBox()
{
  const glm::dmat4 m = vtkPeelMath::BoxFrame(
    glm::dvec3(this->BoxPosition[0], this->BoxPosition[1], this->BoxPosition[2]),
    glm::dvec3(this->BoxRotation[0], this->BoxRotation[1], this->BoxRotation[2]),
    glm::dvec3(this->BoxScale[0], this->BoxScale[1], this->BoxScale[2]));
  vtkNew<vtkMatrix4x4> matrix;
  FromGlm(m, matrix);
  this->SetTemplateMatrix(matrix); // checks it, says what is wrong
}

//------------------------------------------------------------------------------
vtkMatrix4x4* vtkPeel::GetTemplateMatrix()
{
  return this->CurrentMatrix;
}

//------------------------------------------------------------------------------
bool vtkPeel::UpdateTemplateMatrix(const double viewVector[3])
{
  return this->UpdateTemplateMatrix(viewVector, nullptr);
}

//------------------------------------------------------------------------------
bool vtkPeel::UpdateTemplateMatrix(const double viewVector[3], const double rightVector[3])
{
  if (this->OrientationMode == Fixed)
  {
    if (!vtkPeelMath::IsUsableTemplateMatrix(ToGlm(this->FixedMatrix)))
    {
      return false;
    }
    this->CurrentMatrix->DeepCopy(this->FixedMatrix);
    return true;
  }
  const glm::dvec3 v(viewVector[0], viewVector[1], viewVector[2]);
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
  {
    return false;
  }
  glm::dvec3 x;
  const glm::dvec3 p0(this->SurfacePoint[0], this->SurfacePoint[1], this->SurfacePoint[2]);
  const glm::dvec3 s(this->HalfExtents[0], this->HalfExtents[1], this->HalfExtents[2]);
  const glm::dvec3 previous(this->PreviousXAxis[0], this->PreviousXAxis[1], this->PreviousXAxis[2]);
  glm::dmat4 m;
  if (this->OrientationMode == ScreenAligned)
  {
    if (!rightVector || !std::isfinite(rightVector[0]) || !std::isfinite(rightVector[1]) ||
      !std::isfinite(rightVector[2]) || !(glm::length(v) > 0.0))
    {
      return false;
    }
    const glm::dvec3 right(rightVector[0], rightVector[1], rightVector[2]);
    m = vtkPeelMath::ScreenAlignedFrame(p0, this->Depth, s, v, right, previous, &x);
  }
  else
  {
    m = vtkPeelMath::ViewDependentFrame(p0,
      glm::dvec3(this->Normal[0], this->Normal[1], this->Normal[2]), this->Depth, s, v, previous,
      &x);
  }
  if (!vtkPeelMath::IsUsableTemplateMatrix(m))
  {
    return false;
  }
  // The frame changes every time the camera moves: that is not a change of
  // the peel's description, so it does not call Modified().
  FromGlm(m, this->CurrentMatrix);
  this->PreviousXAxis[0] = x.x;
  this->PreviousXAxis[1] = x.y;
  this->PreviousXAxis[2] = x.z;
  return true;
}

//------------------------------------------------------------------------------
vtkImageData* vtkPeel::GetTemplate()
{
  this->TemplateSource->Update();
  return this->TemplateSource->GetOutput();
}

//------------------------------------------------------------------------------
vtkPeelTemplateSource* vtkPeel::GetTemplateSource()
{
  return this->TemplateSource;
}

//------------------------------------------------------------------------------
void vtkPeel::GetTemplateBounds(double bounds[6])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    bounds[2 * axis] = VTK_DOUBLE_MAX;
    bounds[2 * axis + 1] = -VTK_DOUBLE_MAX;
  }
  for (int corner = 0; corner < 8; ++corner)
  {
    const double u[4] = { (corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
      (corner & 4) ? 1.0 : -1.0, 1.0 };
    double p[4];
    this->CurrentMatrix->MultiplyPoint(u, p);
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], p[axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], p[axis]);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPeel::GetPeeledBounds(const double volumeBounds[6], double bounds[6])
{
  vtkPeelMath::PeeledBounds(ToGlm(this->CurrentMatrix), this->IsRigid(),
    vtkPeelMath::AngleFromDegrees<double>(this->GetAngle()), volumeBounds, bounds);
}

//------------------------------------------------------------------------------
void vtkPeel::GetViewIndependentPeeledBounds(const double volumeBounds[6], double bounds[6])
{
  double box[6];
  if (this->OrientationMode == Fixed)
  {
    this->GetPeeledBounds(volumeBounds, box);
  }
  else
  {
    const double* p = this->SurfacePoint;
    const double* n = this->Normal;
    const double* s = this->HalfExtents;
    const bool screen = this->OrientationMode == ScreenAligned;
    const double d = screen ? 0.0 : this->Depth;
    double radius =
      std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) + (screen ? std::abs(this->Depth) : 0.0);
    const double c[3] = { p[0] - d * n[0], p[1] - d * n[1], p[2] - d * n[2] };
    double reach = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      double r2 = 0.0;
      for (int axis = 0; axis < 3; ++axis)
      {
        const double v = volumeBounds[2 * axis + ((corner >> axis) & 1)] - c[axis];
        r2 += v * v;
      }
      reach = std::max(reach, std::sqrt(r2));
    }
    // A box whose sphere cannot reach the volume holds none of it.
    double gap2 = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double below = volumeBounds[2 * axis] - c[axis];
      const double above = c[axis] - volumeBounds[2 * axis + 1];
      const double g = std::max({ below, above, 0.0 });
      gap2 += g * g;
    }
    if (!(std::sqrt(gap2) <= radius))
    {
      std::copy(volumeBounds, volumeBounds + 6, bounds);
      return;
    }
    const double stretch = std::max({ s[0], s[1], s[2] }) / std::min({ s[0], s[1], s[2] });
    radius = std::min(radius, stretch * reach);
    for (int axis = 0; axis < 3; ++axis)
    {
      box[2 * axis] = c[axis] - radius;
      box[2 * axis + 1] = c[axis] + radius;
    }
  }
  std::copy(volumeBounds, volumeBounds + 6, bounds);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (std::isfinite(box[2 * axis]) && std::isfinite(box[2 * axis + 1]))
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], box[2 * axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], box[2 * axis + 1]);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPeel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Angle: " << this->GetAngle() << "\n";
  const int* r = this->TemplateSource->GetResolution();
  os << indent << "TemplateResolution: (" << r[0] << ", " << r[1] << ", " << r[2] << ")\n";
  os << indent << "ThesisRegions: " << (this->GetThesisRegions() ? "On" : "Off") << "\n";
  os << indent << "TemplateType: " << this->TemplateSource->GetTemplateTypeAsString() << "\n";
  os << indent << "CurlFraction: " << this->GetCurlFraction() << "\n";
  os << indent << "SurfacePoint: (" << this->SurfacePoint[0] << ", " << this->SurfacePoint[1]
     << ", " << this->SurfacePoint[2] << ")\n";
  os << indent << "Normal: (" << this->Normal[0] << ", " << this->Normal[1] << ", "
     << this->Normal[2] << ")\n";
  os << indent << "HalfExtents: (" << this->HalfExtents[0] << ", " << this->HalfExtents[1] << ", "
     << this->HalfExtents[2] << ")\n";
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "OrientationMode: " << this->GetOrientationModeAsString() << "\n";
  os << indent << "Box: position (" << this->BoxPosition[0] << ", " << this->BoxPosition[1] << ", "
     << this->BoxPosition[2] << "), rotation (" << this->BoxRotation[0] << ", "
     << this->BoxRotation[1] << ", " << this->BoxRotation[2] << "), scale (" << this->BoxScale[0]
     << ", " << this->BoxScale[1] << ", " << this->BoxScale[2] << ")\n";
  os << indent << "TemplateMatrix:\n";
  this->CurrentMatrix->PrintSelf(os, indent.GetNextIndent());
}
