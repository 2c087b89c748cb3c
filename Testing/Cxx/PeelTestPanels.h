// The side-by-side rendering tests' panels: one peel mapper, volume and
// renderer per panel of a window, their common scene, and the comparisons
// they share (against the stock mapper at angle 0, panels cut out, a blue
// flap's pixels).
#ifndef PeelTestPanels_h
#define PeelTestPanels_h

#include "PeelTestScene.h"

namespace peeltest
{
/// One panel of a side-by-side test image: a peel drawn by its own mapper,
/// volume and renderer.
struct PeelPanel
{
  vtkNew<vtkPeel> Peel;
  vtkNew<vtkPeelVolumeMapper> Mapper;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;

  /// Panel i of n (left to right) in the window: source's first output
  /// drawn with the peel, the blend mode and the phantom preset.
  void SetUp(vtkRenderWindow* window, vtkAlgorithm* source, int blendMode, int i, int n)
  {
    ConfigureMapper(this->Mapper, source);
    this->Mapper->SetPeel(this->Peel);
    this->Mapper->SetBlendMode(blendMode);
    vtkPeelTransferFunctionPresets::ApplyPhantom(this->Property);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetViewport(double(i) / n, 0.0, double(i + 1) / n, 1.0);
    window->AddRenderer(this->Renderer);
  }
};

/// The side-by-side tests' scene: two panels of a 500 x 250 offscreen
/// window, each the phantom drawn with the blend mode and the phantom
/// preset, then configure(panel), a peel placed on the surface along
/// (0.2, -0.6, 1) and the view from azimuth 15, elevation 30.
template <typename Configure>
void SetUpPanelPair(PeelPanel (&panels)[2], vtkRenderWindow* window, vtkPeelPhantomSource* phantom,
  int blendMode, Configure configure)
{
  window->SetOffScreenRendering(1);
  window->SetSize(500, 250);
  const double direction[3] = { 0.2, -0.6, 1.0 };
  for (int i = 0; i < 2; ++i)
  {
    PeelPanel& p = panels[i];
    p.SetUp(window, phantom, blendMode, i, 2);
    configure(p);
    PlaceOnSurface(p.Peel, phantom, direction, 0.5);
    LookAt(p.Renderer, phantom, 15.0, 30.0);
  }
}

/// A peel colour function that draws the flap blue (CountBluePixels).
inline vtkSmartPointer<vtkColorTransferFunction> BlueFlap()
{
  auto blue = vtkSmartPointer<vtkColorTransferFunction>::New();
  blue->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
  blue->AddRGBPoint(255.0, 0.2, 0.3, 0.9);
  return blue;
}

/// Panel i of n side by side (equal widths, left to right) of an RGB image.
inline vtkSmartPointer<vtkImageData> PanelOf(vtkImageData* image, int i, int n)
{
  int dims[3];
  image->GetDimensions(dims);
  const int w = dims[0] / n;
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(w, dims[1], 1);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* from = static_cast<unsigned char*>(image->GetScalarPointer());
  auto* to = static_cast<unsigned char*>(out->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
  {
    std::copy(
      from + 3 * (y * dims[0] + i * w), from + 3 * (y * dims[0] + (i + 1) * w), to + 3 * y * w);
  }
  return out;
}

/// The window with a panel's volume drawn by the stock mapper instead (the
/// same input, property and blend mode; the panel's own volume back after).
inline vtkSmartPointer<vtkImageData> GrabWithStockMapper(
  vtkRenderWindow* window, PeelPanel& panel, vtkAlgorithm* source)
{
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  ConfigureMapper(stock, source);
  stock->SetBlendMode(panel.Mapper->GetBlendMode());
  vtkNew<vtkVolume> stockVolume;
  stockVolume->SetMapper(stock);
  stockVolume->SetProperty(panel.Property);
  panel.Renderer->RemoveVolume(panel.Volume);
  panel.Renderer->AddVolume(stockVolume);
  auto image = Grab(window);
  panel.Renderer->RemoveVolume(stockVolume);
  panel.Renderer->AddVolume(panel.Volume);
  return image;
}

/// The window against the stock mapper drawing the panel (the same input,
/// property and blend mode: GrabWithStockMapper), where the panels' peels
/// are closed: prints the figures and checks the stock image up to
/// rounding (max 1). Returns the window's image.
inline vtkSmartPointer<vtkImageData> CheckClosedAgainstStock(
  vtkRenderWindow* window, PeelPanel& panel, vtkAlgorithm* source)
{
  auto closed = Grab(window);
  auto stock = GrabWithStockMapper(window, panel, source);
  const Difference zero = Compare(closed, stock);
  std::cout << "angle 0 against the stock mapper: max " << zero.Max << ", differing pixels "
            << 100.0 * zero.DiffFraction << "%\n";
  Check(zero.Valid && zero.Max <= 1, "at angle 0, the stock image up to rounding");
  return closed;
}

/// Where a peel's opening is: above its middle, template point (0.5, 0) at
/// the surface's height, in world coordinates (point) and on the
/// renderer's display (a copy: picking moves the renderer's display point).
inline void OpeningPoint(vtkPeel* peel, vtkRenderer* renderer, double point[4], double display[3])
{
  const double* h = peel->GetHalfExtents();
  const double u[4] = { 0.5, 0.0, peel->GetDepth() / h[2], 1.0 };
  peel->GetTemplateMatrix()->MultiplyPoint(u, point);
  renderer->SetWorldPoint(point[0], point[1], point[2], 1.0);
  renderer->WorldToDisplay();
  renderer->GetDisplayPoint(display);
}

/// Pixels of panel i of n (side by side) whose colour is clearly blue: a
/// flap drawn with a blue peel transfer function.
inline int CountBluePixels(vtkImageData* image, int i, int n)
{
  int dims[3];
  image->GetDimensions(dims);
  const int w = dims[0] / n;
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  int count = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = i * w; x < (i + 1) * w; ++x)
    {
      const unsigned char* p = rgb + 3 * (y * dims[0] + x);
      count += (p[2] > 90 && p[2] > p[0] + 40 && p[2] > p[1] + 20) ? 1 : 0;
    }
  }
  return count;
}
}

#endif
