// The rows of TestPeelVolumeMapperParity: each feature of the stock ray
// caster the peel supports, how it is set on a rig's three mappers (and
// the CPU reference's deform filter), its scene and its bounds.
#ifndef PeelParityFeatures_h
#define PeelParityFeatures_h

#include "PeelTestCheck.h"
#include "PeelTestComponents.h"
#include "PeelTestExtreme.h"
#include "PeelTestScene.h"

#include "vtkColorTransferFunction.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPiecewiseFunction.h"

#include <functional>
#include <string>
#include <vector>

namespace peelparity
{
enum Setup
{
  OnePeel,
  TwoPeels,
  FeatureAligned,
  NumberOfSetups
};

struct Bound
{
  double RMSE;
  double BlockRMSE;
};

struct Feature
{
  std::string Name;
  // Configures the property all three mappers share, and the mappers.
  std::function<void(peeltest::Rig&)> Apply;
  // Per sampling mode and setup.
  Bound Bounds[2][NumberOfSetups];
  int AngleZeroMax;
  // The scene: the whole phantom, or its upper half seen from above (a
  // projection of the whole phantom shows its bone shell behind any
  // opening: only with the lower half gone does the peel show), or that
  // half inverted (255 - density: a minimum intensity projection of the
  // phantom shows its air, 0, wherever a ray meets it; inverted, the bone
  // shell is the minimum and air the maximum).
  // Or the whole phantom's scalars of several components
  // (PeelTestComponents.h).
  enum Scenes
  {
    Whole,
    UpperHalf,
    InvertedUpperHalf,
    LabelOverlay,
    LuminanceAlpha,
    RGBA,
    // The upper half's, for projections.
    UpperLabelOverlay,
    UpperRGBA
  };
  bool Upper() const
  {
    return this->Scene == UpperHalf || this->Scene == InvertedUpperHalf ||
      this->Scene == UpperLabelOverlay || this->Scene == UpperRGBA;
  }
  Scenes Scene = Whole;
};

// The three mappers of a rig: the peel's, the stock one and the CPU
// reference's.
inline std::vector<vtkGPUVolumeRayCastMapper*> AllMappers(peeltest::Rig& rig)
{
  return { rig.Mapper.Get(), rig.StockMapper.Get(), rig.ReferenceMapper.Get() };
}

// The blend mode of all three mappers.
inline std::function<void(peeltest::Rig&)> Blend(int mode)
{
  return [mode](peeltest::Rig& rig)
  {
    for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
    {
      m->SetBlendMode(mode);
    }
  };
}

// A reduction that must leave empty space out rather than read the empty
// value there (minimum, average, additive): the blend mode of all three
// mappers, and the CPU reference reads the deform filter's material mask
// as the stock mapper's mask input.
inline std::function<void(peeltest::Rig&)> Reduce(int mode)
{
  return [mode](peeltest::Rig& rig)
  {
    Blend(mode)(rig);
    rig.UseMaterialMask();
  };
}

// A binary mask (the mapper's SetMaskInput) that masks out the half of the
// volume beyond a plane through the peel's opening (x above the phantom's
// centre plus a tenth of its x semi-axis), on the peel mapper and the
// stock mapper; the CPU reference deforms with the same mask, read where
// each value comes from, and draws its material mask as the stock mapper's
// binary mask.
inline void MaskHalf(peeltest::Rig& rig)
{
  vtkImageData* image = vtkImageData::SafeDownCast(rig.StockMapper->GetInput());
  double bounds[6];
  image->GetBounds(bounds);
  const double cut = 0.5 * (bounds[0] + bounds[1]) + 0.1 * 0.5 * (bounds[1] - bounds[0]);
  auto mask = peeltest::MaskBeyondX(image, cut);
  for (vtkGPUVolumeRayCastMapper* m : { static_cast<vtkGPUVolumeRayCastMapper*>(rig.Mapper.Get()),
         static_cast<vtkGPUVolumeRayCastMapper*>(rig.StockMapper.Get()) })
  {
    m->SetMaskInput(mask);
    m->SetMaskTypeToBinary();
  }
  rig.Deform->SetBinaryMaskData(mask);
  rig.UseMaterialMask();
}

// For modes that draw every fragment of the ray caster's box opaque
// (black where nothing adds up: additive blending, the average of
// independent components). With the window's multisampling the stock
// box's silhouette pixels are partly covered; the peel's proxy box is
// larger and decides by the ray through the pixel's centre, so there the
// two differ (additive, 4 samples: up to 38 levels in 0.9% of the pixels,
// all on the silhouette). Without multisampling both draw the same pixels.
// The CPU reference's box is the deform filter's output, grown to hold the
// flap, and the stock mapper paints all of it, where the peel draws
// nothing beside the volume and the flap. On a black background, as such
// renderings are usually shown, the two agree there and the comparison
// sees the peel.
inline void OpaqueBox(peeltest::Rig& rig)
{
  rig.Window->SetMultiSamples(0);
  rig.Renderer->SetBackground(0.0, 0.0, 0.0);
}

// Cropping on all three mappers: the sub-volume left of a plane through
// the peel's opening (x below the phantom's centre plus a fifth of its x
// semi-axis), in the displayed space as the ray caster crops.
inline void Crop(peeltest::Rig& rig)
{
  double bounds[6];
  vtkImageData::SafeDownCast(rig.StockMapper->GetInputDataObject(0, 0))->GetBounds(bounds);
  const double cut = 0.5 * (bounds[0] + bounds[1]) + 0.2 * 0.5 * (bounds[1] - bounds[0]);
  for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
  {
    m->CroppingOn();
    m->SetCroppingRegionPlanes(
      bounds[0] - 1.0, cut, bounds[2] - 1.0, bounds[3] + 1.0, bounds[4] - 1.0, bounds[5] + 1.0);
    m->SetCroppingRegionFlagsToSubVolume();
  }
}

// A gradient-opacity function over the phantom's scalar range, as 3D
// Slicer's presets carry one: homogeneous tissue fades, boundaries stay.
inline void AddGradientOpacity(vtkVolumeProperty* property)
{
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(0.0, 0.0);
  gradient->AddPoint(5.0, 0.05);
  gradient->AddPoint(25.0, 1.0);
  gradient->AddPoint(255.0, 1.0);
  property->SetGradientOpacity(gradient);
}

// The phantom preset as a 2D transfer function over the input's scalar
// range (vtkPeelTransferFunctionPresets::ApplyPhantom2D); the CPU reference
// decides region 3 by the table's visibility rule. Its gradient magnitudes
// are central differences per voxel of its twice finer grid, half the
// input's on a smooth field; the table's boundary ramp ends at a fraction
// of the phantom's boundary gradients, and on this scene the finer grid's
// cut faces matter more (one peel, shaded: RMSE 9.6 on the finer grid, 10.0
// on the input's).
inline void Table2D(peeltest::Rig& rig)
{
  double range[2];
  vtkImageData::SafeDownCast(rig.StockMapper->GetInput())->GetScalarRange(range);
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(rig.Property, range);
  vtkNew<vtkPiecewiseFunction> visible;
  vtkPeelTransferFunction2D::ComputeVisibility(
    rig.Property->GetTransferFunction2D(), range, visible);
  rig.Deform->SetScalarOpacity(visible);
}

// Several components, drawn with the scene's settings; the CPU reference
// reads them the same way.
inline std::function<void(peeltest::Rig&)> Components(peeltest::ComponentScene scene)
{
  return [scene](peeltest::Rig& rig)
  {
    peeltest::ApplyComponents(rig.Property, scene);
    peeltest::MatchComponents(rig.Deform, rig.Property, scene);
  };
}

// Bounds: the largest values measured in either sampling mode, plus 20%.
// AngleZeroMax: the largest channel difference at angle 0 (jittering: one
// pixel in 65536 differs by 2, where the lattice arithmetic rounds
// differently from the stock ray's).
inline std::vector<Feature> Features()
{
  return {
    { "composite", [](peeltest::Rig&) {},
      { { { 10.6, 5.3 }, { 10.5, 5.2 }, { 9.0, 3.0 } },
        { { 10.6, 5.3 }, { 10.5, 5.2 }, { 9.0, 3.0 } } },
      1 },
    { "gradient opacity, shaded", [](peeltest::Rig& rig) { AddGradientOpacity(rig.Property); },
      { { { 10.5, 5.9 }, { 10.6, 5.8 }, { 9.4, 3.4 } },
        { { 10.5, 5.9 }, { 10.6, 5.8 }, { 9.4, 3.4 } } },
      1 },
    { "gradient opacity, unshaded",
      [](peeltest::Rig& rig)
      {
        AddGradientOpacity(rig.Property);
        rig.Property->ShadeOff();
      },
      { { { 10.0, 6.1 }, { 9.9, 5.8 }, { 9.1, 4.0 } },
        { { 10.0, 6.1 }, { 9.9, 5.8 }, { 9.1, 4.0 } } },
      1 },
    { "jittering",
      [](peeltest::Rig& rig)
      {
        for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
        {
          m->UseJitteringOn();
        }
      },
      { { { 10.6, 5.2 }, { 10.5, 5.1 }, { 8.9, 2.9 } },
        { { 10.6, 5.2 }, { 10.5, 5.1 }, { 8.9, 2.9 } } },
      2 },
    { "cropping", Crop,
      { { { 8.6, 3.9 }, { 8.6, 4.0 }, { 7.5, 1.9 } },
        { { 8.6, 3.9 }, { 8.6, 4.0 }, { 7.5, 1.9 } } },
      1 },
    { "binary mask", MaskHalf,
      { { { 9.9, 3.92 }, { 9.9, 4.0 }, { 8.4, 2.13 } },
        { { 9.9, 3.92 }, { 9.9, 4.0 }, { 8.4, 2.13 } } },
      1 },
    { "maximum intensity", Blend(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND),
      { { { 8.4, 3.6 }, { 8.9, 3.7 }, { 6.8, 3.1 } },
        { { 8.4, 3.6 }, { 8.9, 3.7 }, { 6.8, 3.1 } } },
      0, Feature::UpperHalf },
    { "minimum intensity",
      [](peeltest::Rig& rig)
      {
        Reduce(vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)(rig);
        peeltest::InvertedPhantomColors(rig.Property);
        // The CPU reference's empty value is air's, which a minimum never
        // picks: where the stock mapper interpolates between material and
        // empty points beside the mask's boundary, the empty value does not
        // win the minimum.
        rig.Deform->SetEmptyValue(255.0);
      },
      { { { 8.1, 3.2 }, { 8.5, 3.3 }, { 6.4, 2.63 } },
        { { 8.1, 3.2 }, { 8.5, 3.3 }, { 6.4, 2.63 } } },
      0, Feature::InvertedUpperHalf },
    { "average intensity",
      [](peeltest::Rig& rig)
      {
        Reduce(vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)(rig);
        // Air left out of the average, as a user of a CT or MRI would.
        for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
        {
          m->SetAverageIPScalarRange(20.0, 255.0);
        }
      },
      { { { 1.8, 1.07 }, { 2.0, 1.16 }, { 3.5, 2.4 } },
        { { 1.8, 1.07 }, { 2.0, 1.16 }, { 3.5, 2.4 } } },
      1, Feature::UpperHalf },
    { "additive",
      [](peeltest::Rig& rig)
      {
        Reduce(vtkVolumeMapper::ADDITIVE_BLEND)(rig);
        OpaqueBox(rig);
      },
      { { { 4.6, 1.79 }, { 5.2, 1.69 }, { 6.2, 2.2 } },
        { { 4.6, 1.79 }, { 5.2, 1.69 }, { 6.2, 2.2 } } },
      0, Feature::UpperHalf },
    { "slice",
      [](peeltest::Rig& rig)
      {
        Blend(vtkVolumeMapper::SLICE_BLEND)(rig);
        // A plane across the peels' openings, face on to the view.
        peeltest::PhantomSlice(
          rig.Property, vtkImageData::SafeDownCast(rig.StockMapper->GetInput()));
      },
      { { { 11.2, 3.45 }, { 11.2, 3.45 }, { 7.8, 1.52 } },
        { { 11.2, 3.45 }, { 11.2, 3.45 }, { 7.8, 1.52 } } },
      0 },
    { "2D transfer function, shaded", Table2D,
      { { { 11.5, 6.5 }, { 11.6, 6.4 }, { 10.2, 4.2 } },
        { { 11.5, 6.5 }, { 11.6, 6.4 }, { 10.2, 4.2 } } },
      1 },
    { "2D transfer function, unshaded",
      [](peeltest::Rig& rig)
      {
        Table2D(rig);
        rig.Property->ShadeOff();
      },
      { { { 8.3, 5.4 }, { 8.2, 5.3 }, { 7.4, 3.95 } },
        { { 8.3, 5.4 }, { 8.2, 5.3 }, { 7.4, 3.95 } } },
      1 },
    { "two independent components", Components(peeltest::LabelOverlay),
      { { { 10.5, 5.2 }, { 10.5, 5.2 }, { 9.2, 3.25 } },
        { { 10.5, 5.2 }, { 10.5, 5.2 }, { 9.2, 3.25 } } },
      1, Feature::LabelOverlay },
    { "luminance and alpha", Components(peeltest::LuminanceAlpha),
      { { { 3.85, 2.5 }, { 4.05, 2.55 }, { 4.45, 2.95 } },
        { { 3.85, 2.5 }, { 4.05, 2.55 }, { 4.45, 2.95 } } },
      1, Feature::LuminanceAlpha },
    { "RGBA", Components(peeltest::RGBA),
      { { { 10.6, 5.8 }, { 10.4, 5.3 }, { 9.5, 4.4 } },
        { { 10.6, 5.8 }, { 10.4, 5.3 }, { 9.5, 4.4 } } },
      1, Feature::RGBA },
    { "two independent components, maximum intensity",
      [](peeltest::Rig& rig)
      {
        Components(peeltest::LabelOverlay)(rig);
        Blend(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND)(rig);
      },
      { { { 8.0, 3.3 }, { 8.45, 3.45 }, { 6.65, 3.1 } },
        { { 8.0, 3.3 }, { 8.45, 3.45 }, { 6.65, 3.1 } } },
      0, Feature::UpperLabelOverlay },
    { "RGBA, maximum intensity",
      [](peeltest::Rig& rig)
      {
        Components(peeltest::RGBA)(rig);
        Blend(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND)(rig);
      },
      { { { 6.3, 2.8 }, { 6.65, 2.8 }, { 5.55, 2.45 } },
        { { 6.3, 2.8 }, { 6.65, 2.8 }, { 5.55, 2.45 } } },
      0, Feature::UpperRGBA },
    { "two independent components, average intensity",
      [](peeltest::Rig& rig)
      {
        Components(peeltest::LabelOverlay)(rig);
        Reduce(vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)(rig);
        // Independent components' average paints its whole box, as
        // additive blending does.
        OpaqueBox(rig);
        for (vtkGPUVolumeRayCastMapper* m : AllMappers(rig))
        {
          m->SetAverageIPScalarRange(20.0, 255.0);
        }
      },
      { { { 1.7, 1.1 }, { 1.9, 1.2 }, { 3.9, 2.85 } },
        { { 1.7, 1.1 }, { 1.9, 1.2 }, { 3.9, 2.85 } } },
      1, Feature::UpperLabelOverlay },
    { "two independent components, isosurface, unshaded",
      [](peeltest::Rig& rig)
      {
        Components(peeltest::LabelOverlay)(rig);
        Blend(vtkVolumeMapper::ISOSURFACE_BLEND)(rig);
        peeltest::PhantomIsosurfaces(rig.Property);
        rig.Property->ShadeOff();
      },
      { { { 3.25, 0.82 }, { 3.35, 0.82 }, { 3.7, 0.98 } },
        { { 3.25, 0.82 }, { 3.35, 0.82 }, { 3.7, 0.98 } } },
      0, Feature::LabelOverlay },
    { "isosurface, unshaded",
      [](peeltest::Rig& rig)
      {
        Blend(vtkVolumeMapper::ISOSURFACE_BLEND)(rig);
        peeltest::PhantomIsosurfaces(rig.Property);
        // Unshaded, the comparison sees where the surfaces are. Lit, an
        // opaque surface's colour is its normal's, and on the cut faces
        // both renderings' normals are step and grid noise (the CPU
        // reference's checkered grid, the shader's stripes where the cut
        // meets the samples), which hides the peel: measured on this scene,
        // block RMSE 4.0 against 4.8 for the control 30 degrees off.
        // TestPeelVolumeMapperIsosurface shows the lit surfaces.
        rig.Property->ShadeOff();
      },
      { { { 3.2, 0.82 }, { 3.35, 0.80 }, { 3.7, 0.98 } },
        { { 3.2, 0.82 }, { 3.35, 0.80 }, { 3.7, 0.98 } } },
      0 },
  };
}

}

#endif
