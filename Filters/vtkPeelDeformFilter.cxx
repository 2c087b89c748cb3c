#include "vtkPeelDeformFilter.h"
#include "vtkPeelDeformPipeline.h"
#include "vtkPeelDeformWorker.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPeel.h"
#include "vtkPeelFeatureField.h"
#include "vtkPeelImageInterpolator.h"
#include "vtkPeelMath.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPeelStack.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPeelDeformFilter);

namespace
{
using vtkPeelDeformPipeline::DataToGrid;
using vtkPeelDeformPipeline::GrowExtent;
using vtkPeelDeformPipeline::RequestedExtent;
using vtkPeelDeformWorker::BinaryMask;
using vtkPeelDeformWorker::FeatureDistance;
using vtkPeelDeformWorker::OutputWorker;
using vtkPeelDeformWorker::VolumeInterpolator;
using vtkPeelMatrix::ToGlm;
}

//------------------------------------------------------------------------------
vtkPeelDeformFilter::vtkPeelDeformFilter()
  : Peels(nullptr)
  , EmptyValue(std::nan(""))
  , Subdivision(1)
  , SmoothRegions(true)
  , MaximumNumberOfPoints(vtkIdType(1) << 28)
  , Alignment(vtkPeelFeatureField::Axis)
  , FeatureField(vtkPeelFeatureField::New())
  , ViewVector{ 0.0, 0.0, 0.0 }
{
  vtkNew<vtkPeelStack> peels;
  vtkPeelStack::Hold(this, this->Peels, this->PeelsObserver, peels);
  // Port 1: the optional feature mask (label image); 2: the binary mask.
  this->SetNumberOfInputPorts(3);
  this->SetMaterialMaskArrayName("vtkPeelMaterialMask");
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port >= 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
vtkPeelDeformFilter::~vtkPeelDeformFilter()
{
  vtkPeelStack::Hold(this, this->Peels, this->PeelsObserver, nullptr);
  this->FeatureField->Delete();
  this->SetMaterialMaskArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetPeels(vtkPeelStack* peels)
{
  // The stack's membership events modify the filter (Hold); its peels'
  // changes reach the filter through GetMTime.
  if (vtkPeelStack::Hold(
        this, this->Peels, this->PeelsObserver, peels ? peels : vtkNew<vtkPeelStack>().Get()))
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetPeel(vtkPeel* peel)
{
  this->Peels->SetPeel(peel);
}

//------------------------------------------------------------------------------
vtkPeel* vtkPeelDeformFilter::GetPeel(int i)
{
  return this->Peels->GetPeel(i);
}

//------------------------------------------------------------------------------
bool vtkPeelDeformFilter::AddPeel(vtkPeel* peel)
{
  return this->Peels->AddPeel(peel);
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::RemovePeel(vtkPeel* peel)
{
  this->Peels->RemovePeel(peel);
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::RemoveAllPeels()
{
  this->Peels->RemoveAllPeels();
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::GetNumberOfPeels()
{
  return this->Peels->GetNumberOfPeels();
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetFeatureMask(vtkImageData* mask)
{
  if (mask != this->FeatureField->GetMask())
  {
    this->FeatureField->SetMask(mask);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkPeelDeformFilter::GetFeatureMask()
{
  return this->FeatureField->GetMask();
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetFeatureLabel(int label)
{
  if (label != this->FeatureField->GetLabel())
  {
    this->FeatureField->SetLabel(label);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::GetFeatureLabel()
{
  return this->FeatureField->GetLabel();
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetBinaryMaskData(vtkImageData* mask)
{
  this->SetInputData(2, mask);
}

//------------------------------------------------------------------------------
vtkImageData* vtkPeelDeformFilter::GetBinaryMask()
{
  return this->GetNumberOfInputConnections(2) > 0
    ? vtkImageData::SafeDownCast(this->GetInputDataObject(2, 0))
    : nullptr;
}

//------------------------------------------------------------------------------
bool vtkPeelDeformFilter::IsComponent(int component)
{
  if (component < 0 || component > 3)
  {
    vtkErrorMacro("There is no component " << component << ": scalars have 1 to 4.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetScalarOpacity(int component, vtkPiecewiseFunction* opacity)
{
  if (this->IsComponent(component) && this->ScalarOpacities[component] != opacity)
  {
    this->ScalarOpacities[component] = opacity;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkPeelDeformFilter::GetScalarOpacity(int component)
{
  return component >= 0 && component <= 3 ? this->ScalarOpacities[component].Get() : nullptr;
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::SetComponentWeight(int component, double weight)
{
  weight = std::isnan(weight) ? 1.0 : std::min(std::max(weight, 0.0), 1.0);
  if (this->IsComponent(component) && this->ComponentWeights[component] != weight)
  {
    this->ComponentWeights[component] = weight;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkPeelDeformFilter::GetComponentWeight(int component)
{
  return component >= 0 && component <= 3 ? this->ComponentWeights[component] : 0.0;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPeelDeformFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  t = std::max(t, this->Peels->GetMTime());
  for (vtkPiecewiseFunction* opacity : this->ScalarOpacities)
  {
    t = opacity ? std::max(t, opacity->GetMTime()) : t;
  }
  if (this->Alignment == vtkPeelFeatureField::Feature)
  {
    t = std::max(t, this->FeatureField->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // A refused input or size leaves no output, not the last one.
  auto refuse = [outInfo]()
  {
    if (vtkImageData* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 0;
  };
  int extent[6];
  double origin[3], spacing[3];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  const std::string problem =
    vtkPeelDeformPipeline::GeometryProblem(extent, origin, spacing, this->Subdivision);
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return refuse();
  }
  double inputBounds[6], dims[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    dims[axis] = static_cast<double>(extent[2 * axis + 1]) - extent[2 * axis] + 1.0;
    inputBounds[2 * axis] = origin[axis] + extent[2 * axis] * spacing[axis];
    inputBounds[2 * axis + 1] = origin[axis] + extent[2 * axis + 1] * spacing[axis];
    spacing[axis] /= this->Subdivision;
    extent[2 * axis] *= this->Subdivision;
    extent[2 * axis + 1] *= this->Subdivision;
  }
  const bool hasView =
    this->ViewVector[0] != 0.0 || this->ViewVector[1] != 0.0 || this->ViewVector[2] != 0.0;
  for (int i = 0; hasView && i < this->Peels->GetNumberOfPeels(); ++i)
  {
    vtkPeel* peel = this->Peels->GetPeel(i);
    if (peel->GetOrientationMode() != vtkPeel::ViewDependent)
    {
      continue;
    }
    const double* v = this->ViewVector;
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double unit[3] = { v[0] / length, v[1] / length, v[2] / length };
    if (!peel->UpdateTemplateMatrix(unit))
    {
      vtkErrorMacro("Cannot orient peel " << i << " for the view vector (" << v[0] << ", " << v[1]
                                          << ", " << v[2] << ").");
    }
  }
  // The template boxes of the usable peels, in the input's grid space.
  vtkNew<vtkMatrix4x4> dataToGrid;
  DataToGrid(inInfo, origin, dataToGrid);
  double box[6];
  this->Peels->GetTemplateBounds(box, dataToGrid);
  if (box[0] <= box[1])
  {
    double peeled[6];
    this->Peels->GetPeeledBounds(inputBounds, peeled, dataToGrid);
    GrowExtent(box, peeled, origin, spacing, extent);
  }
  // Subdivision and the boxes together, before anything is allocated. An
  // output of the input's own points is always allowed: the input holds as
  // many.
  double outDims[3], points = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    outDims[axis] = static_cast<double>(extent[2 * axis + 1]) - extent[2 * axis] + 1.0;
    points *= outDims[axis];
  }
  const double inputPoints = dims[0] * dims[1] * dims[2];
  double subdivided = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    subdivided *= (dims[axis] - 1.0) * this->Subdivision + 1.0;
  }
  if (points > std::max(inputPoints, static_cast<double>(this->MaximumNumberOfPoints)))
  {
    vtkErrorMacro("The output would have "
      << outDims[0] << " x " << outDims[1] << " x " << outDims[2] << " = " << points
      << " points (input " << dims[0] << " x " << dims[1] << " x " << dims[2] << ", Subdivision "
      << this->Subdivision << (points > subdivided ? ", grown to hold the template box" : "")
      << "), more than MaximumNumberOfPoints (" << this->MaximumNumberOfPoints
      << "); use a smaller Subdivision or box, or raise the limit.");
    return refuse();
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  // Pieces (ParaView's ranks) are computed as sub-extents.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // The masks (ports 1, 2) are read whole: the feature's field needs it,
  // and a sample's source may lie anywhere.
  for (vtkInformation* maskInfo :
    { inputVector[1]->GetInformationObject(0), inputVector[2]->GetInformationObject(0) })
  {
    if (!maskInfo)
    {
      continue;
    }
    int maskWhole[6];
    maskInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), maskWhole);
    maskInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), maskWhole, 6);
    maskInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    maskInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  int whole[6], piece[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  RequestedExtent(outInfo, piece);
  double origin[3], spacing[3];
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  // The default empty value is the minimum over the whole input, and
  // without a peel there is nothing to bound: the whole input.
  const int count = this->Peels->GetNumberOfPeels();
  const bool empty = whole[1] < whole[0] || whole[3] < whole[2] || whole[5] < whole[4];
  if (count == 0 || std::isnan(this->EmptyValue) || empty)
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
    return 1;
  }
  // The piece reads the input at its own points and, through the peels, at
  // their sources (the pre-image of the piece, vtkPeelStack::GetSourceBounds).
  // Grown by the interpolation's voxel, that is all the piece needs.
  double pieceBounds[6], need[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double step = spacing[axis] / this->Subdivision;
    pieceBounds[2 * axis] = origin[axis] + piece[2 * axis] * step;
    pieceBounds[2 * axis + 1] = origin[axis] + piece[2 * axis + 1] * step;
  }
  vtkNew<vtkMatrix4x4> dataToGrid;
  DataToGrid(inInfo, origin, dataToGrid);
  this->Peels->GetSourceBounds(pieceBounds, need, dataToGrid);
  int extent[6];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double lo = std::floor((need[2 * axis] - origin[axis]) / spacing[axis]) - 1.0;
    const double hi = std::ceil((need[2 * axis + 1] - origin[axis]) / spacing[axis]) + 1.0;
    // Within the whole extent; a piece that reads nothing of the input (all
    // of it empty) still gets one voxel, so that the input is not empty.
    const double first = whole[2 * axis], last = whole[2 * axis + 1];
    extent[2 * axis] = static_cast<int>(std::min(std::max(lo, first), last));
    extent[2 * axis + 1] =
      static_cast<int>(std::max(std::min(hi, last), static_cast<double>(extent[2 * axis])));
    if (!std::isfinite(lo) || !std::isfinite(hi))
    {
      extent[2 * axis] = whole[2 * axis];
      extent[2 * axis + 1] = whole[2 * axis + 1];
    }
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  // The extent is the request: not a piece of a split that the source
  // would make of its own (ParaView's ranks ask for pieces).
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Every allocation of the filter is made below Deform: one that fails
  // (the output's values or the input's copy) throws
  // std::bad_alloc, is reported here and leaves an empty output, never an
  // abort.
  try
  {
    return this->Deform(inputVector, outputVector);
  }
  catch (const std::bad_alloc&)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    vtkErrorMacro(<< vtkPeelDeformPipeline::OutOfMemoryMessage(
                    outInfo, vtkImageData::GetData(inputVector[0])));
    if (vtkImageData* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 0;
  }
}

//------------------------------------------------------------------------------
int vtkPeelDeformFilter::Deform(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!scalars || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input has no point scalars to deform.");
    return 0;
  }
  const int components = scalars->GetNumberOfComponents();
  if (components < 1 || components > 4 ||
    (!this->IndependentComponents && components != 2 && components != 4))
  {
    vtkErrorMacro("The input scalars have "
      << components
      << " components; the peel reads 1 to 4 independent components, or 2 or 4 dependent ones "
         "(IndependentComponentsOff: luminance and alpha, RGBA).");
    return 0;
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The input scalars have " << scalars->GetNumberOfTuples() << " tuples for "
                                            << input->GetNumberOfPoints() << " points.");
    return 0;
  }

  FeatureDistance feature;
  if (vtkImageData* connected = vtkImageData::GetData(inputVector[1]))
  {
    this->FeatureField->SetMask(connected); // the pipeline's mask wins
  }
  const std::string featureProblem = this->Alignment == vtkPeelFeatureField::Feature
    ? vtkPeelDeformPipeline::ReadFeature(
        this->FeatureField, inputVector[0]->GetInformationObject(0), input, feature)
    : std::string();
  if (!featureProblem.empty())
  {
    vtkErrorMacro("Cannot align the peel with the feature: " << featureProblem << ".");
    return 0;
  }

  VolumeInterpolator volume;
  volume.SetGeometry(input);
  double origin[3], spacing[3];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  vtkPeelDeformWorker::ComponentVolume multiple;
  double emptyValues[4];
  vtkPeelDeformWorker::ReadVolumes(scalars, this->EmptyValue, volume, multiple, emptyValues);

  int extent[6];
  RequestedExtent(outInfo, extent);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  output->SetSpacing(
    spacing[0] / this->Subdivision, spacing[1] / this->Subdivision, spacing[2] / this->Subdivision);
  const vtkIdType points = output->GetNumberOfPoints();
  vtkSmartPointer<vtkFloatArray> values = vtkPeelDeformPipeline::NewFloatScalars(
    scalars->GetName() ? scalars->GetName() : "Scalars", components, points);
  output->GetPointData()->SetScalars(values);
  vtkNew<vtkUnsignedCharArray> material;
  if (this->GenerateMaterialMask)
  {
    material->SetName(this->MaterialMaskArrayName ? this->MaterialMaskArrayName : "");
    material->SetNumberOfValues(points);
    output->GetPointData()->AddArray(material);
  }

  BinaryMask mask;
  if (vtkImageData* maskImage = vtkImageData::GetData(inputVector[2]))
  {
    int whole[6];
    inputVector[0]->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    const std::string problem = vtkPeelDeformWorker::ReadBinaryMask(maskImage, whole, input, mask);
    if (!problem.empty())
    {
      vtkErrorMacro("The binary mask cannot be used: " << problem << ".");
      return 0;
    }
  }
  OutputWorker worker;
  worker.Volume.Volume = &volume;
  worker.Volume.Mask = mask.Pass.empty() ? nullptr : &mask;
  worker.Origin = volume.Origin;
  worker.Spacing = volume.Spacing / static_cast<double>(this->Subdivision);
  worker.Opacity = this->ScalarOpacities[0];
  worker.EmptyValue = emptyValues[0];
  multiple.Mask = worker.Volume.Mask;
  multiple.Visible.Independent = this->IndependentComponents != 0;
  for (int c = 0; c < 4; ++c)
  {
    multiple.Visible.Opacity[c] = this->ScalarOpacities[c];
    multiple.Visible.Weight[c] = this->ComponentWeights[c];
  }
  worker.Components = components > 1 ? &multiple : nullptr;
  std::copy(emptyValues, emptyValues + 4, worker.EmptyValues);
  worker.SmoothRegions = this->SmoothRegions;
  worker.Out = values->GetPointer(0);
  worker.Mask = this->GenerateMaterialMask ? material->GetPointer(0) : nullptr;
  std::copy(extent, extent + 6, worker.Extent);
  worker.Feature = this->Alignment == vtkPeelFeatureField::Feature ? &feature : nullptr;
  std::vector<std::string> problems;
  // The peels are in data space; values are read and written in the grid's
  // space (origin + index * spacing), which the direction turns into it.
  worker.Stages = vtkPeelMath::StagesInFrame(
    this->Peels->GetStages(&problems), glm::inverse(vtkPeelMatrix::GridToData(input)));
  for (const std::string& problem : problems)
  {
    vtkErrorMacro(<< problem << "; it is left out.");
  }
  const vtkIdType rows =
    static_cast<vtkIdType>(extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1);
  if (output->GetNumberOfPoints() > 0)
  {
    vtkSMPTools::For(0, rows, worker);
  }
  // Dependent components are drawn as colour by their type (the ray caster
  // draws float RGBA white): they keep the input's.
  if (components > 1 && !this->IndependentComponents)
  {
    output->GetPointData()->SetScalars(
      vtkPeelDeformPipeline::ToScalarType(values, scalars->GetDataType()));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPeelDeformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Peels:\n";
  this->Peels->PrintSelf(os, indent.GetNextIndent());
  for (int c = 0; c < 4; ++c)
  {
    os << indent << "ScalarOpacity(" << c << "): " << this->ScalarOpacities[c].Get()
       << ", ComponentWeight(" << c << "): " << this->ComponentWeights[c] << "\n";
  }
  os << indent << "IndependentComponents: " << this->IndependentComponents << "\n";
  os << indent << "EmptyValue: " << this->EmptyValue << "\n";
  os << indent << "Subdivision: " << this->Subdivision << "\n";
  os << indent << "SmoothRegions: " << (this->SmoothRegions ? "On" : "Off") << "\n";
  os << indent << "MaximumNumberOfPoints: " << this->MaximumNumberOfPoints << "\n";
  os << indent << "Alignment: " << this->GetAlignmentAsString() << "\n";
  os << indent << "GenerateMaterialMask: " << (this->GenerateMaterialMask ? "On" : "Off") << "\n";
  os << indent << "MaterialMaskArrayName: "
     << (this->MaterialMaskArrayName ? this->MaterialMaskArrayName : "(none)") << "\n";
  os << indent << "ViewVector: (" << this->ViewVector[0] << ", " << this->ViewVector[1] << ", "
     << this->ViewVector[2] << ")\n";
  os << indent << "FeatureField:\n";
  this->FeatureField->PrintSelf(os, indent.GetNextIndent());
}
