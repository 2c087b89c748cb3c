// Scalars of several components for PeelAway's rendering tests, built from
// the phantom, with the volume settings that draw them:
//  - LabelOverlay: two independent components, the density and the labels
//    (times 40) as an overlay that shows the feature in yellow, as a
//    segmentation or a second modality is overlaid;
//  - LuminanceAlpha: two dependent components (luminance, alpha): the
//    density coloured by the phantom preset, opaque by the labels;
//  - RGBA: four dependent components: the preset's colours of the density
//    as data, and the density as alpha through the preset's opacity.
#ifndef PeelTestComponents_h
#define PeelTestComponents_h

#include "vtkAlgorithmOutput.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageAppendComponents.h"
#include "vtkImageMapToColors.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

namespace peeltest
{
enum ComponentScene
{
  LabelOverlay,
  LuminanceAlpha,
  RGBA
};

/// A scene's scalars from the phantom's density and labels (or a piece of
/// them), as an algorithm whose output the mappers read (unsigned char,
/// every component).
inline vtkSmartPointer<vtkImageAppendComponents> MakeComponents(
  vtkAlgorithmOutput* density, vtkAlgorithmOutput* labelled, ComponentScene scene)
{
  auto append = vtkSmartPointer<vtkImageAppendComponents>::New();
  vtkNew<vtkImageShiftScale> labels; // 40 per label: the feature (6) is 240
  labels->SetInputConnection(labelled);
  labels->SetScale(40.0);
  labels->SetOutputScalarTypeToUnsignedChar();
  labels->ClampOverflowOn();
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantom(color, opacity);
  vtkNew<vtkImageMapToColors> colors;
  colors->SetInputConnection(density);
  colors->SetLookupTable(color);
  colors->SetOutputFormatToRGB();
  append->AddInputConnection(scene == RGBA ? colors->GetOutputPort() : density);
  append->AddInputConnection(scene == RGBA ? density : labels->GetOutputPort());
  append->Update();
  return append;
}

/// The whole phantom's scalars for a scene.
inline vtkSmartPointer<vtkImageAppendComponents> MakeComponents(
  vtkPeelPhantomSource* phantom, ComponentScene scene)
{
  return MakeComponents(phantom->GetOutputPort(0), phantom->GetOutputPort(1), scene);
}

/// The volume settings that draw a scene's components (the phantom preset
/// first, then the scene's own).
inline void ApplyComponents(vtkVolumeProperty* property, ComponentScene scene)
{
  vtkPeelTransferFunctionPresets::ApplyPhantom(property);
  property->SetIndependentComponents(scene == LabelOverlay);
  if (scene == LabelOverlay)
  {
    vtkNew<vtkColorTransferFunction> yellow;
    yellow->AddRGBPoint(0.0, 1.0, 0.85, 0.1);
    yellow->AddRGBPoint(255.0, 1.0, 0.85, 0.1);
    vtkNew<vtkPiecewiseFunction> feature;
    feature->AddPoint(0.0, 0.0);
    feature->AddPoint(220.0, 0.0);
    feature->AddPoint(240.0, 0.5);
    feature->AddPoint(255.0, 0.5);
    property->SetColor(1, yellow);
    property->SetScalarOpacity(1, feature);
    property->SetComponentWeight(1, 1.0);
  }
  else if (scene == LuminanceAlpha)
  {
    // Alpha by label: the skin faint, the deeper layers more opaque.
    vtkNew<vtkPiecewiseFunction> byLabel;
    byLabel->AddPoint(0.0, 0.0);
    byLabel->AddPoint(40.0, 0.03);
    byLabel->AddPoint(200.0, 0.2);
    byLabel->AddPoint(240.0, 0.8);
    byLabel->AddPoint(255.0, 0.8);
    property->SetScalarOpacity(byLabel);
  }
}

/// A deform filter decides region 3 by the settings that draw a scene's
/// components (independent: one function and weight each; dependent: the
/// first function).
inline void MatchComponents(
  vtkPeelDeformFilter* deform, vtkVolumeProperty* property, ComponentScene scene)
{
  deform->SetIndependentComponents(property->GetIndependentComponents());
  deform->SetScalarOpacity(0, property->GetScalarOpacity(0));
  if (scene == LabelOverlay)
  {
    deform->SetScalarOpacity(1, property->GetScalarOpacity(1));
    deform->SetComponentWeight(0, property->GetComponentWeight(0));
    deform->SetComponentWeight(1, property->GetComponentWeight(1));
  }
}
}

#endif
