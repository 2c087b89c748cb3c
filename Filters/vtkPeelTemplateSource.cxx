#include "vtkPeelTemplateSource.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPeelMath.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPeelTemplateSource);

namespace
{
// Grid spacing of an axis with n points spanning [-1, 1].
double AxisSpacing(int n)
{
  return 2.0 / (n - 1);
}

// Template coordinate of grid index i. Written as -1 + 2i/(n-1) rather than
// -1 + i*h so that the last point is exactly +1 (63 * (2/63) is not 2) and
// stays inside the closed box.
double GridCoordinate(int i, int n)
{
  return -1.0 + (2.0 * i) / (n - 1);
}

// Fills rows (y, z) of the update extent; one SMP task per batch of rows.
struct TemplateFiller
{
  float* Data;
  int Extent[6];
  int Resolution[3];
  vtkPeelMath::PeelAngle<double> Angle;
  bool ThesisRegions;
  bool Curl = false;
  vtkPeelMath::CurlParameters CurlShape;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const int j = this->Extent[2] + static_cast<int>(row % ny);
      const int k = this->Extent[4] + static_cast<int>(row / ny);
      float* out = this->Data + 4 * row * nx;
      for (int i = this->Extent[0]; i <= this->Extent[1]; ++i, out += 4)
      {
        const glm::dvec3 u(GridCoordinate(i, this->Resolution[0]),
          GridCoordinate(j, this->Resolution[1]), GridCoordinate(k, this->Resolution[2]));
        const auto sample = this->Curl
          ? vtkPeelMath::EvaluateCurlPeel(u, this->CurlShape, this->ThesisRegions)
          : vtkPeelMath::EvaluateRigidPeel(u, this->Angle, this->ThesisRegions);
        out[0] = static_cast<float>(sample.Displacement.x);
        out[1] = static_cast<float>(sample.Displacement.y);
        out[2] = static_cast<float>(sample.Displacement.z);
        out[3] = static_cast<float>(sample.Area);
      }
    }
  }
};

}

//------------------------------------------------------------------------------
vtkPeelTemplateSource::vtkPeelTemplateSource()
  : Resolution{ 64, 64, 64 }
  , Angle(90.0)
  , ThesisRegions(false)
  , TemplateType(Rigid)
  , CurlFraction(0.5)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
const char* vtkPeelTemplateSource::GetTemplateTypeAsString()
{
  return this->TemplateType == Curl ? "Curl" : "Rigid";
}

//------------------------------------------------------------------------------
void vtkPeelTemplateSource::SetResolution(int rx, int ry, int rz)
{
  const int r[3] = { std::min(std::max(rx, MinimumResolution), MaximumResolution),
    std::min(std::max(ry, MinimumResolution), MaximumResolution),
    std::min(std::max(rz, MinimumResolution), MaximumResolution) };
  if (r[0] != this->Resolution[0] || r[1] != this->Resolution[1] || r[2] != this->Resolution[2])
  {
    std::copy(r, r + 3, this->Resolution);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelTemplateSource::SetAngle(double degrees)
{
  if (!std::isfinite(degrees))
  {
    vtkErrorMacro(
      "The peel angle must be a finite number of degrees in [0, 180]; got " << degrees << ".");
    return;
  }
  const double clamped = std::min(std::max(degrees, 0.0), 180.0);
  if (clamped != this->Angle)
  {
    this->Angle = clamped;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelTemplateSource::SetCurlFraction(double fraction)
{
  if (std::isnan(fraction))
  {
    vtkErrorMacro("The curl fraction must be a number in [0.05, 1]; got NaN.");
    return;
  }
  const double clamped = std::min(std::max(fraction, 0.05), 1.0);
  if (clamped != this->CurlFraction)
  {
    this->CurlFraction = clamped;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPeelTemplateSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Resolution[0] - 1, 0, this->Resolution[1] - 1, 0,
    this->Resolution[2] - 1 };
  const double origin[3] = { -1.0, -1.0, -1.0 };
  const double spacing[3] = { AxisSpacing(this->Resolution[0]), AxisSpacing(this->Resolution[1]),
    AxisSpacing(this->Resolution[2]) };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPeelTemplateSource::ExecuteDataWithInformation(
  vtkDataObject* output, vtkInformation* outInfo)
{
  vtkImageData* image = this->AllocateOutputData(output, outInfo);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  auto* values = vtkFloatArray::SafeDownCast(scalars);
  if (!values || values->GetNumberOfComponents() != 4)
  {
    vtkErrorMacro("Could not allocate a 4-component float template.");
    return;
  }
  values->SetName(GetTemplateArrayName());

  TemplateFiller filler;
  filler.Data = values->GetPointer(0);
  image->GetExtent(filler.Extent);
  std::copy(this->Resolution, this->Resolution + 3, filler.Resolution);
  filler.Angle = vtkPeelMath::AngleFromDegrees<double>(this->Angle);
  filler.ThesisRegions = this->ThesisRegions;
  filler.Curl = this->TemplateType == Curl;
  filler.CurlShape = vtkPeelMath::MakeCurl(this->Angle, this->CurlFraction);

  const vtkIdType rows = static_cast<vtkIdType>(filler.Extent[3] - filler.Extent[2] + 1) *
    (filler.Extent[5] - filler.Extent[4] + 1);
  if (rows > 0 && filler.Extent[1] >= filler.Extent[0])
  {
    vtkSMPTools::For(0, rows, filler);
  }
}

//------------------------------------------------------------------------------
void vtkPeelTemplateSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: (" << this->Resolution[0] << ", " << this->Resolution[1] << ", "
     << this->Resolution[2] << ")\n";
  os << indent << "Angle: " << this->Angle << "\n";
  os << indent << "ThesisRegions: " << (this->ThesisRegions ? "On" : "Off") << "\n";
  os << indent << "TemplateType: " << this->GetTemplateTypeAsString() << "\n";
  os << indent << "CurlFraction: " << this->CurlFraction << "\n";
}
