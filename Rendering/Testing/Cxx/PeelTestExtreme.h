// Helpers of the extreme-case tests: one volume rendered three
// ways in one window (the peel mapper, the stock ray caster, and the CPU
// reference: vtkPeelDeformFilter's output through the stock ray caster),
// checks for non-finite matrices and pixels, and the screen region of the
// template box.
#ifndef PeelTestExtreme_h
#define PeelTestExtreme_h

#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkAssignAttribute.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelTemplateSource.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

namespace peeltest
{
/// True when all 16 entries are finite.
inline bool FiniteMatrix(vtkMatrix4x4* m)
{
  for (int i = 0; i < 16; ++i)
  {
    if (!std::isfinite(m->GetElement(i / 4, i % 4)))
    {
      return false;
    }
  }
  return true;
}

/// True when the window's float RGBA pixels (read after the last render)
/// are all finite and in [0, 1].
inline bool FinitePixels(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> rgba;
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgba, 0);
  if (rgba->GetNumberOfValues() != 4 * static_cast<vtkIdType>(size[0]) * size[1])
  {
    return false;
  }
  for (vtkIdType i = 0; i < rgba->GetNumberOfValues(); ++i)
  {
    const float v = rgba->GetValue(i);
    if (!std::isfinite(v) || v < 0.f || v > 1.f)
    {
      return false;
    }
  }
  return true;
}

/// Pixel-bounds (x0, x1, y0, y1) of the projection of the peel's template
/// box, grown by margin pixels and clamped to the window.
/// With grow > 0: of the box's axis-aligned bounds grown by grow (data units).
inline void TemplateScreenBox(
  vtkRenderer* renderer, vtkPeel* peel, int margin, int box[4], double grow = 0.0)
{
  const int* size = renderer->GetRenderWindow()->GetSize();
  double lo[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX }, hi[2] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  vtkMatrix4x4* m = peel->GetTemplateMatrix();
  double bounds[6];
  peel->GetTemplateBounds(bounds);
  for (int corner = 0; corner < 8; ++corner)
  {
    const double u[4] = { (corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
      (corner & 4) ? 1.0 : -1.0, 1.0 };
    double p[4];
    m->MultiplyPoint(u, p);
    if (grow > 0.0)
    {
      for (int a = 0; a < 3; ++a)
      {
        p[a] = ((corner >> a) & 1) ? bounds[2 * a + 1] + grow : bounds[2 * a] - grow;
      }
    }
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], d[a]);
      hi[a] = std::max(hi[a], d[a]);
    }
  }
  for (int a = 0; a < 2; ++a)
  {
    box[2 * a] = static_cast<int>(std::max(0.0, std::min(lo[a] - margin, size[a] - 1.0)));
    box[2 * a + 1] = static_cast<int>(std::max(0.0, std::min(hi[a] + margin, size[a] - 1.0)));
  }
}

/// Where two images differ by more than `level` (8-bit), inside and outside
/// a pixel box: the fraction of the box's pixels, and of the others.
struct RegionDifference
{
  double Inside = 0.0;
  double Outside = 0.0;
};

inline RegionDifference CompareInBox(vtkImageData* a, vtkImageData* b, const int box[4], int level)
{
  RegionDifference r;
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  int dims[3];
  a->GetDimensions(dims);
  vtkIdType in = 0, out = 0, inDiff = 0, outDiff = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const vtkIdType i = x + static_cast<vtkIdType>(y) * dims[0];
      int delta = 0;
      for (int c = 0; c < 3; ++c)
      {
        delta =
          std::max(delta, std::abs(int(pa->GetValue(3 * i + c)) - int(pb->GetValue(3 * i + c))));
      }
      const bool inside = x >= box[0] && x <= box[1] && y >= box[2] && y <= box[3];
      (inside ? in : out) += 1;
      (inside ? inDiff : outDiff) += delta > level;
    }
  }
  r.Inside = in ? double(inDiff) / in : 0.0;
  r.Outside = out ? double(outDiff) / out : 0.0;
  return r;
}

/// Bounds of TestPeelVolumeMapperDeformReference (GPU vs CPU reference).
constexpr double ReferenceRMSEBound = 10.7;
constexpr double ReferenceBlockRMSEBound = 5.4;

/**
 * One input rendered by the peel mapper, the stock mapper and the CPU
 * reference in one offscreen window. Each has its own vtkVolume (the peel
 * mapper installs its replacements on its volume's shader property); they
 * share one vtkVolumeProperty.
 */
struct Rig
{
  vtkNew<vtkPeel> Peel;
  vtkNew<vtkPeelVolumeMapper> Mapper;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> StockMapper;
  vtkNew<vtkPeelDeformFilter> Deform;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> ReferenceMapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> PeelVolume;
  vtkNew<vtkVolume> StockVolume;
  vtkNew<vtkVolume> ReferenceVolume;
  // The deform filter's material mask as scalars (UseMaterialMask).
  vtkNew<vtkAssignAttribute> MaterialMask;
  bool MaterialMaskUsed = false;
  vtkNew<vtkImageData> MaskImage;
  vtkNew<vtkImageData> ReferenceImage;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkTest::ErrorObserver> Errors;

  Rig(vtkAlgorithm* source, int size)
  {
    vtkPeelTransferFunctionPresets::ApplyPhantom(this->Property);
    ConfigureMapper(this->Mapper, source);
    ConfigureMapper(this->StockMapper, source);
    this->Deform->SetInputConnection(source->GetOutputPort(0));
    this->Deform->SetPeel(this->Peel);
    this->Deform->SetScalarOpacity(this->Property->GetScalarOpacity());
    this->Deform->SetSubdivision(2);
    ConfigureMapper(this->ReferenceMapper, this->Deform);
    this->Mapper->SetPeel(this->Peel);
    vtkVolume* volumes[3] = { this->PeelVolume, this->StockVolume, this->ReferenceVolume };
    vtkVolumeMapper* mappers[3] = { this->Mapper, this->StockMapper, this->ReferenceMapper };
    for (int i = 0; i < 3; ++i)
    {
      volumes[i]->SetProperty(this->Property);
      volumes[i]->SetMapper(mappers[i]);
    }
    this->Renderer->AddVolume(this->PeelVolume);
    ConfigureWindow(this->Window, this->Renderer, size, size);
    for (vtkObject* o : { static_cast<vtkObject*>(this->Peel.Get()),
           static_cast<vtkObject*>(this->Mapper.Get()), static_cast<vtkObject*>(this->Deform.Get()),
           static_cast<vtkObject*>(this->Peel->GetTemplateSource()) })
    {
      o->AddObserver(vtkCommand::ErrorEvent, this->Errors);
      o->AddObserver(vtkCommand::WarningEvent, this->Errors);
    }
  }

  /// Renders one of the three volumes (0 peel, 1 stock, 2 CPU reference).
  vtkSmartPointer<vtkImageData> Render(int which)
  {
    vtkVolume* volumes[3] = { this->PeelVolume, this->StockVolume, this->ReferenceVolume };
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(volumes[which]);
    return Grab(this->Window);
  }
  vtkSmartPointer<vtkImageData> RenderPeel() { return this->Render(0); }
  vtkSmartPointer<vtkImageData> RenderStock() { return this->Render(1); }
  vtkSmartPointer<vtkImageData> RenderReference()
  {
    if (this->MaterialMaskUsed)
    {
      // VTK 9.1's ray caster misplaces a mask whose extent does not start
      // at 0 (the deform filter's output extent grows below 0 and starts
      // where its input's does): the volume and the mask are drawn from
      // copies whose extents start at 0, at the same place.
      this->MaterialMask->Update();
      this->ReferenceImage->DeepCopy(this->Deform->GetOutput());
      this->MaskImage->DeepCopy(this->MaterialMask->GetOutput());
      StartExtentAtZero(this->ReferenceImage);
      StartExtentAtZero(this->MaskImage);
      this->ReferenceMapper->SetInputData(this->ReferenceImage);
      this->ReferenceMapper->SetMaskInput(this->MaskImage);
    }
    return this->Render(2);
  }

  /// The CPU reference leaves empty space out: the stock mapper reads the
  /// deform filter's material mask as its (binary) mask input.
  void UseMaterialMask()
  {
    this->Deform->GenerateMaterialMaskOn();
    this->MaterialMask->SetInputConnection(this->Deform->GetOutputPort());
    this->MaterialMask->Assign(
      "vtkPeelMaterialMask", vtkDataSetAttributes::SCALARS, vtkAssignAttribute::POINT_DATA);
    this->ReferenceMapper->SetMaskTypeToBinary(); // the default is a label map
    this->MaterialMaskUsed = true;
  }

  /// The peel image after a render also passes the basic checks: a finite
  /// matrix, finite pixels, no unexpected errors.
  vtkSmartPointer<vtkImageData> RenderPeelChecked(const std::string& what)
  {
    auto image = this->RenderPeel();
    Check(FiniteMatrix(this->Peel->GetTemplateMatrix()), what + ": a finite template matrix");
    Check(FinitePixels(this->Window), what + ": finite pixels");
    return image;
  }

  /// An unexpected error or warning is a failure (and is cleared).
  void CheckNoMessages(const std::string& what)
  {
    if (this->Errors->GetError() || this->Errors->GetWarning())
    {
      std::cerr << "unexpected message: " << this->Errors->GetErrorMessage()
                << this->Errors->GetWarningMessage() << "\n";
      Check(false, what + ": no errors or warnings");
      this->Errors->Clear();
    }
  }
};

/// "RMSE r, max m, block b" for a report line.
inline std::string Describe(const Difference& d)
{
  std::ostringstream s;
  s << "RMSE " << d.RMSE << ", max " << d.Max << ", block RMSE " << d.BlockRMSE << ", "
    << 100.0 * d.DiffFraction << "% px differ";
  return s.str();
}
}

#endif
