// Bad feature masks: a mask on another grid (other
// dimensions, a shifted origin, other spacing), of another type (float
// labels, two components, no scalars), with no voxel of the label, and no
// mask at all. Each gives the mapper and vtkPeelDeformFilter an error that
// names the problem, once however often it renders; the mapper then renders
// the peel axis-aligned (the axis-aligned image exactly, finite pixels) and
// the filter produces nothing; the mask is never modified. A good mask set
// afterwards works again, without errors.
#include "PeelTestExtreme.h"

#include "vtkExecutive.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageCast.h"
#include "vtkPointData.h"

#include <functional>
#include <string>

namespace
{
using peeltest::Check;

vtkSmartPointer<vtkImageData> Copy(vtkImageData* image)
{
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  return copy;
}
}

int TestPeelVolumeMapperFeatureBadInput(int, char*[])
{
  auto phantom = peeltest::MakePhantom(48);
  vtkImageData* labels = phantom->GetLabelOutput();
  peeltest::Rig rig(phantom, 96);
  peeltest::PlaceOverFeature(rig.Peel, phantom);
  rig.Peel->SetAngle(120.0);
  peeltest::LookAt(rig.Renderer, phantom, 20.0, 50.0);
  rig.Deform->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, rig.Errors);
  auto axisAligned = rig.Render(0);

  // The bad masks.
  auto coarse = peeltest::MakePhantom(40);
  auto shifted = Copy(labels);
  shifted->SetOrigin(0.5, 0.0, 0.0);
  auto stretched = Copy(labels);
  stretched->SetSpacing(1.0, 1.0, 1.5);
  vtkNew<vtkImageCast> cast;
  cast->SetInputData(labels);
  cast->SetOutputScalarTypeToFloat();
  cast->Update();
  vtkNew<vtkImageAppendComponents> twice;
  twice->AddInputData(labels);
  twice->AddInputData(labels);
  twice->Update();
  auto bare = vtkSmartPointer<vtkImageData>::New();
  bare->CopyStructure(labels);
  struct BadMask
  {
    const char* What;
    vtkImageData* Mask;
    int Label;
    const char* Message;
  };
  const BadMask cases[] = {
    { "other dimensions", coarse->GetLabelOutput(), vtkPeelPhantomSource::Feature,
      "on another grid" },
    { "shifted origin", shifted, vtkPeelPhantomSource::Feature, "on another grid" },
    { "other spacing", stretched, vtkPeelPhantomSource::Feature, "on another grid" },
    { "float labels", cast->GetOutput(), vtkPeelPhantomSource::Feature, "labels must be integers" },
    { "two components", twice->GetOutput(), vtkPeelPhantomSource::Feature, "has 2 components" },
    { "no scalars", bare, vtkPeelPhantomSource::Feature, "has no point scalars" },
    { "no voxel of the label", labels, 42, "has no voxel of label 42" },
    { "no mask", nullptr, vtkPeelPhantomSource::Feature, "no feature mask is set" },
  };
  for (const BadMask& c : cases)
  {
    const uint64_t before = c.Mask ? peeltest::HashScalars(c.Mask) : 0;
    rig.Errors->Clear();
    rig.Mapper->SetFeatureMask(c.Mask);
    rig.Mapper->SetFeatureLabel(c.Label);
    rig.Mapper->SetAlignmentToFeature();
    auto image = rig.Render(0);
    Check(peeltest::FinitePixels(rig.Window), std::string(c.What) + ": finite pixels");
    rig.Render(0);
    const std::string mapperMessage = rig.Errors->GetErrorMessage();
    std::cout << c.What << ": " << mapperMessage;
    Check(mapperMessage.find(c.Message) != std::string::npos &&
        mapperMessage.find("axis-aligned") != std::string::npos,
      std::string(c.What) + ": the mapper's error names the problem");
    Check(mapperMessage.find(c.Message) == mapperMessage.rfind(c.Message),
      std::string(c.What) + ": the error is given once");
    const auto d = peeltest::Compare(image, axisAligned);
    Check(d.Valid && d.Max == 0, std::string(c.What) + ": the axis-aligned image");

    rig.Errors->Clear();
    rig.Deform->SetFeatureMask(c.Mask);
    rig.Deform->SetFeatureLabel(c.Label);
    rig.Deform->SetAlignmentToFeature();
    rig.Deform->Update();
    Check(rig.Errors->GetErrorMessage().find(c.Message) != std::string::npos,
      std::string(c.What) + ": the filter's error names the problem");
    Check(!c.Mask || peeltest::HashScalars(c.Mask) == before,
      std::string(c.What) + ": the mask is not modified");
  }

  // A good mask again: feature-aligned, no errors, another image.
  rig.Errors->Clear();
  rig.Mapper->SetFeatureMask(labels);
  rig.Mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  auto aligned = rig.Render(0);
  rig.Deform->SetFeatureMask(labels);
  rig.Deform->SetFeatureLabel(vtkPeelPhantomSource::Feature);
  rig.Deform->Update();
  Check(rig.Errors->GetErrorMessage().empty(), "a good mask: no errors");
  Check(peeltest::Compare(aligned, axisAligned).Max > 0, "a good mask: aligned with the feature");
  return peeltest::Result();
}
