// One feature's three configurations in BenchPeelVolumeMapper, under its
// own volume property and blend mode: the peel mapper with the feature at
// 110 degrees, the stock mapper with it on the original volume, and the
// stock mapper with it on the CPU-peeled volume (the feature's own
// vtkPeelDeformFilter, following the fixed copy of the peel; region 3
// decided by the property's scalar opacity unless the feature sets
// another).
#ifndef BenchPeelFeature_h
#define BenchPeelFeature_h

#include "PeelTestComponents.h"
#include "PeelTestScene.h"

#include "vtkAlgorithm.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelTransferFunction2D.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <memory>
#include <string>
#include <vector>

struct BenchPeelFeature
{
  std::string Name;
  int BlendMode;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPeelVolumeMapper> PeelMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> StockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> DeformedMapper;
  vtkNew<vtkPeelDeformFilter> Deform;

  // What the peel mapper and the stock mapper draw (the CPU-peeled one
  // draws the filter's output of it).
  vtkSmartPointer<vtkAlgorithm> Source;

  BenchPeelFeature(
    const std::string& name, int blendMode, vtkAlgorithm* source, vtkPeel* peel, vtkPeel* fixedPeel)
    : Name(name)
    , BlendMode(blendMode)
    , Source(source)
  {
    vtkPeelTransferFunctionPresets::ApplyPhantom(this->Property);
    this->PeelMapper->SetPeel(peel);
    this->Deform->SetInputConnection(source->GetOutputPort(0));
    this->Deform->SetPeel(fixedPeel);
    this->Deform->SetScalarOpacity(this->Property->GetScalarOpacity());
  }

  /// Configuration role of three: 0 the peel mapper, 1 the stock mapper, 2
  /// the stock mapper on the CPU-peeled volume.
  vtkOpenGLGPUVolumeRayCastMapper* Mapper(int role)
  {
    return role == 0 ? static_cast<vtkOpenGLGPUVolumeRayCastMapper*>(this->PeelMapper)
      : role == 1    ? this->StockMapper.Get()
                     : this->DeformedMapper.Get();
  }

  /// The configuration's name, as the benchmark prints it.
  std::string ConfigurationName(int role) const
  {
    return (role == 0      ? "peel mapper, 110, "
               : role == 1 ? "stock mapper, "
                           : "stock, CPU-peeled, ") +
      this->Name;
  }
};

/// The benchmark's features: isosurface blending (the phantom's two lit
/// surfaces, peeltest::PhantomIsosurfaces), slice blending (a plane across
/// the peel's axis, peeltest::PhantomSlice), a 2D transfer function
/// (vtkPeelTransferFunctionPresets::ApplyPhantom2D; the CPU-peeled volume
/// decides region 3 by its visibility), two independent components (the
/// phantom and its label overlay) and RGBA colour data
/// (PeelTestComponents.h).
inline std::vector<std::unique_ptr<BenchPeelFeature>> MakeBenchFeatures(
  vtkPeelPhantomSource* phantom, vtkPeel* peel, vtkPeel* fixedPeel)
{
  std::vector<std::unique_ptr<BenchPeelFeature>> features;
  auto add = [&](const char* name, int blendMode, vtkAlgorithm* source) -> BenchPeelFeature&
  {
    features.emplace_back(new BenchPeelFeature(name, blendMode, source, peel, fixedPeel));
    return *features.back();
  };
  BenchPeelFeature& iso = add("isosurfaces", vtkVolumeMapper::ISOSURFACE_BLEND, phantom);
  peeltest::PhantomIsosurfaces(iso.Property);
  BenchPeelFeature& slice = add("slice", vtkVolumeMapper::SLICE_BLEND, phantom);
  peeltest::PhantomSlice(slice.Property, phantom->GetOutput());
  BenchPeelFeature& table = add("2D transfer function", vtkVolumeMapper::COMPOSITE_BLEND, phantom);
  double range[2];
  phantom->GetOutput()->GetScalarRange(range);
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(table.Property, range);
  vtkNew<vtkPiecewiseFunction> visibility;
  vtkPeelTransferFunction2D::ComputeVisibility(
    table.Property->GetTransferFunction2D(), range, visibility);
  table.Deform->SetScalarOpacity(visibility);
  const peeltest::ComponentScene scenes[2] = { peeltest::LabelOverlay, peeltest::RGBA };
  const char* const names[2] = { "two components", "RGBA" };
  for (int i = 0; i < 2; ++i)
  {
    BenchPeelFeature& several =
      add(names[i], vtkVolumeMapper::COMPOSITE_BLEND, peeltest::MakeComponents(phantom, scenes[i]));
    peeltest::ApplyComponents(several.Property, scenes[i]);
    peeltest::MatchComponents(several.Deform, several.Property, scenes[i]);
  }
  return features;
}

#endif
