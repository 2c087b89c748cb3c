// One feature's three configurations in BenchPeelVolumeMapper, under its
// own volume property and blend mode: the peel mapper with the feature at
// 110 degrees, the stock mapper with it on the original volume, and the
// stock mapper with it on the CPU-peeled volume (the feature's own
// vtkPeelDeformFilter, following the fixed copy of the peel; region 3
// decided by the property's scalar opacity unless the feature sets
// another).
#ifndef BenchPeelFeature_h
#define BenchPeelFeature_h

#include "vtkAlgorithm.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <string>

struct BenchPeelFeature
{
  std::string Name;
  int BlendMode;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkPeelVolumeMapper> PeelMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> StockMapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> DeformedMapper;
  vtkNew<vtkPeelDeformFilter> Deform;

  BenchPeelFeature(
    const std::string& name, int blendMode, vtkAlgorithm* source, vtkPeel* peel, vtkPeel* fixedPeel)
    : Name(name)
    , BlendMode(blendMode)
  {
    vtkPeelTransferFunctionPresets::ApplyPhantom(this->Property);
    this->PeelMapper->SetPeel(peel);
    this->Deform->SetInputConnection(source->GetOutputPort(0));
    this->Deform->SetPeel(fixedPeel);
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

#endif
