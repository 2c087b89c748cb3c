// Shared scene for PeelAway's rendering tests: the phantom, its transfer
// functions, a peel placed on its top surface, cameras, and image helpers.
#ifndef PeelTestScene_h
#define PeelTestScene_h

#include "PeelTestCheck.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace peeltest
{
/// The phantom at n^3 voxels, spacing 1.
inline vtkSmartPointer<vtkPeelPhantomSource> MakePhantom(int n)
{
  auto phantom = vtkSmartPointer<vtkPeelPhantomSource>::New();
  phantom->SetDimensions(n, n, n);
  phantom->Update();
  return phantom;
}

/**
 * Places an explore-mode peel on the phantom's outer surface where the
 * outward normal is (nx, ny, nz) (an ellipsoid point with that normal), with
 * the thesis's half extents (0.6, 0.5, 0.6 of the semi-axes, as a fraction of
 * the smallest) and a cut at depth * (smallest semi-axis).
 */
inline void PlaceOnSurface(
  vtkPeel* peel, vtkPeelPhantomSource* phantom, const double direction[3], double depth)
{
  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  // The ellipsoid point with outward normal n is c + a^2 n / |a n|.
  double n[3] = { direction[0], direction[1], direction[2] };
  const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& v : n)
  {
    v /= nl;
  }
  const double an =
    std::sqrt(a[0] * a[0] * n[0] * n[0] + a[1] * a[1] * n[1] * n[1] + a[2] * a[2] * n[2] * n[2]);
  double p[3];
  double normal[3];
  for (int i = 0; i < 3; ++i)
  {
    p[i] = c[i] + a[i] * a[i] * n[i] / an;
    normal[i] = (p[i] - c[i]) / (a[i] * a[i]);
  }
  const double r = std::min(a[0], std::min(a[1], a[2]));
  peel->SetSurfacePoint(p);
  peel->SetNormal(normal);
  peel->SetHalfExtents(0.6 * r, 0.5 * r, 0.6 * r);
  peel->SetDepth(depth * r);
}

/**
 * Places an explore-mode peel on the phantom's outer surface straight above
 * (+z) its inner feature, with the cut plane through the feature's centre
 * and a box deep and wide enough to open the way down to it (x and z half
 * extents = the depth, thesis §3.2.2; y 0.6 of it).
 */
inline void PlaceOverFeature(vtkPeel* peel, vtkPeelPhantomSource* phantom)
{
  double c[3], a[3], f[3], radius;
  phantom->GetOuterEllipsoid(c, a);
  vtkPeelPhantomSource::GetFeatureSphere(f, &radius);
  double p[3] = { c[0] + a[0] * f[0], c[1] + a[1] * f[1], 0.0 };
  double r2 = 0.0;
  for (int i = 0; i < 2; ++i)
  {
    r2 += (p[i] - c[i]) * (p[i] - c[i]) / (a[i] * a[i]);
  }
  p[2] = c[2] + a[2] * std::sqrt(1.0 - r2);
  double normal[3];
  for (int i = 0; i < 3; ++i)
  {
    normal[i] = (p[i] - c[i]) / (a[i] * a[i]);
  }
  const double depth = p[2] - (c[2] + a[2] * f[2]);
  peel->SetSurfacePoint(p);
  peel->SetNormal(normal);
  peel->SetHalfExtents(depth, 0.6 * depth, depth);
  peel->SetDepth(depth);
}

/// Places peel b on the floor of peel a's opening: at the centre of the cut
/// under the flap (template point (0.5, 0, 0) of a), with a's normal, a box
/// of 0.45 of a's and a cut 0.35 of a's z half extent below that floor.
inline void PlaceOnFloor(vtkPeel* b, vtkPeel* a)
{
  vtkMatrix4x4* m = a->GetTemplateMatrix();
  const double u[4] = { 0.5, 0.0, 0.0, 1.0 };
  double p[4];
  m->MultiplyPoint(u, p);
  const double* h = a->GetHalfExtents();
  b->SetSurfacePoint(p[0], p[1], p[2]);
  b->SetNormal(m->GetElement(0, 2), m->GetElement(1, 2), m->GetElement(2, 2));
  b->SetHalfExtents(0.45 * h[0], 0.45 * h[1], 0.45 * h[2]);
  b->SetDepth(0.35 * h[2]);
}

/// A volume with the phantom preset on the given mapper.
inline vtkSmartPointer<vtkVolume> MakeVolume(vtkVolumeMapper* mapper)
{
  auto volume = vtkSmartPointer<vtkVolume>::New();
  vtkNew<vtkVolumeProperty> property;
  vtkPeelTransferFunctionPresets::ApplyPhantom(property);
  volume->SetProperty(property);
  volume->SetMapper(mapper);
  return volume;
}

/// Feeds a ray caster the phantom with a fixed sample distance of half a
/// voxel (no automatic adjustment, so images are reproducible).
inline void ConfigureMapper(vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkAlgorithm* source)
{
  mapper->SetInputConnection(source->GetOutputPort(0));
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(0.5);
}

/// The transfer function of the inverted phantom (255 - density): the
/// phantom preset's colours and opacities at 255 - value, so each layer keeps
/// its look; air (255) is transparent. Refills the property's own functions,
/// so that whoever shares them (a deform filter's scalar opacity, which
/// decides where a flap shows) sees the new ones.
inline void InvertedPhantomColors(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantom(color, opacity);
  vtkColorTransferFunction* invertedColor = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* invertedOpacity = property->GetScalarOpacity();
  invertedColor->RemoveAllPoints();
  invertedOpacity->RemoveAllPoints();
  for (int v = 0; v <= 255; v += 5)
  {
    double rgb[3];
    color->GetColor(255 - v, rgb);
    invertedColor->AddRGBPoint(v, rgb[0], rgb[1], rgb[2]);
    invertedOpacity->AddPoint(v, opacity->GetValue(255 - v));
  }
}

/// Isovalues and transfer functions for isosurface blending on the
/// phantom: a surface between fat and muscle (100, half opaque, the
/// skin's colour) and one inside the bone shell (225, opaque, bone white);
/// material from 60 up is visible. Refills the property's own functions, as
/// InvertedPhantomColors does.
inline void PhantomIsosurfaces(vtkVolumeProperty* property)
{
  property->GetIsoSurfaceValues()->SetNumberOfContours(2);
  property->GetIsoSurfaceValues()->SetValue(0, 100.0);
  property->GetIsoSurfaceValues()->SetValue(1, 225.0);
  vtkColorTransferFunction* color = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  color->RemoveAllPoints();
  opacity->RemoveAllPoints();
  color->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
  color->AddRGBPoint(100.0, 0.9, 0.6, 0.5);
  color->AddRGBPoint(200.0, 0.2, 0.9, 0.3);
  color->AddRGBPoint(225.0, 1.0, 1.0, 0.9);
  color->AddRGBPoint(255.0, 1.0, 1.0, 1.0);
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(60.0, 0.5);
  opacity->AddPoint(150.0, 0.5);
  opacity->AddPoint(220.0, 1.0);
  opacity->AddPoint(255.0, 1.0);
}

/// Slice blending on the phantom (image: its density): the plane across
/// the direction (0.2, -0.6, 1), along which the image tests' peels open
/// and look, at 0.65 of the image's half height from its centre, so that it
/// cuts their openings face on; every tissue opaque (from 40 up) in the
/// phantom preset's colours, air transparent. Refills the property's own
/// opacity function, as InvertedPhantomColors does.
inline void PhantomSlice(vtkVolumeProperty* property, vtkImageData* image)
{
  double bounds[6];
  image->GetBounds(bounds);
  const double* centre = image->GetCenter();
  const double length = std::sqrt(0.2 * 0.2 + 0.6 * 0.6 + 1.0);
  const double n[3] = { 0.2 / length, -0.6 / length, 1.0 / length };
  const double along = 0.65 * 0.5 * (bounds[5] - bounds[4]);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(centre[0] + along * n[0], centre[1] + along * n[1], centre[2] + along * n[2]);
  plane->SetNormal(n[0], n[1], n[2]);
  property->SetSliceFunction(plane);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(20.0, 0.0);
  opacity->AddPoint(40.0, 1.0);
  opacity->AddPoint(255.0, 1.0);
}

/// Where two RGB images of one size differ by more than `level` in the sum
/// of their channels: how many pixels, and how many of them are darker in
/// `after`.
struct Changes
{
  vtkIdType Changed = 0;
  vtkIdType Darker = 0;
};
inline Changes CountChanges(vtkImageData* before, vtkImageData* after, int level = 48)
{
  auto* a = vtkUnsignedCharArray::SafeDownCast(before->GetPointData()->GetScalars());
  auto* b = vtkUnsignedCharArray::SafeDownCast(after->GetPointData()->GetScalars());
  Changes changes;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    int sumBefore = 0, sumAfter = 0;
    for (int c = 0; c < 3; ++c)
    {
      sumBefore += a->GetValue(3 * i + c);
      sumAfter += b->GetValue(3 * i + c);
    }
    if (std::abs(sumAfter - sumBefore) > level)
    {
      ++changes.Changed;
      changes.Darker += sumAfter < sumBefore;
    }
  }
  return changes;
}

/// A binary mask on an image's grid: 1 where x <= cut, 0 beyond.
inline vtkSmartPointer<vtkImageData> MaskBeyondX(vtkImageData* image, double cut)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->CopyStructure(image);
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (vtkIdType id = 0; id < mask->GetNumberOfPoints(); ++id)
  {
    double p[3];
    mask->GetPoint(id, p);
    mask->GetPointData()->GetScalars()->SetTuple1(id, p[0] <= cut ? 1.0 : 0.0);
  }
  return mask;
}

/// The same image with its extent starting at 0 (the origin moved so that
/// every point stays where it was; images without a direction matrix).
inline void StartExtentAtZero(vtkImageData* image)
{
  int extent[6];
  double origin[3], spacing[3];
  image->GetExtent(extent);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int axis = 0; axis < 3; ++axis)
  {
    origin[axis] += extent[2 * axis] * spacing[axis];
    extent[2 * axis + 1] -= extent[2 * axis];
    extent[2 * axis] = 0;
  }
  image->SetOrigin(origin);
  image->SetExtent(extent);
}

/// An offscreen window with one renderer on the test background.
inline void ConfigureWindow(vtkRenderWindow* window, vtkRenderer* renderer, int w, int h)
{
  renderer->SetBackground(0.1, 0.1, 0.15);
  window->SetOffScreenRendering(1);
  window->SetSize(w, h);
  window->AddRenderer(renderer);
}

/**
 * The common test scene: a phantom, a peel, the peel mapper rendering it,
 * its volume, a renderer and an offscreen window.
 */
struct Scene
{
  vtkSmartPointer<vtkPeelPhantomSource> Phantom;
  vtkNew<vtkPeel> Peel;
  vtkNew<vtkPeelVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  Scene(vtkPeelPhantomSource* phantom, int width, int height)
    : Phantom(phantom)
  {
    ConfigureMapper(this->Mapper, phantom);
    this->Mapper->SetPeel(this->Peel);
    this->Volume = MakeVolume(this->Mapper);
    this->Renderer->AddVolume(this->Volume);
    ConfigureWindow(this->Window, this->Renderer, width, height);
  }
};

/**
 * The CPU reference of docs/DESIGN.md §5 for a scene: vtkPeelDeformFilter on its
 * phantom with the scene's peels' rules (the scene volume's scalar opacity,
 * a twice finer grid) drawn by the stock ray caster. Add peels to Deform.
 */
struct CpuReference
{
  vtkNew<vtkPeelDeformFilter> Deform;
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;

  explicit CpuReference(Scene& scene)
  {
    this->Deform->SetInputConnection(scene.Phantom->GetOutputPort(0));
    this->Deform->SetScalarOpacity(scene.Volume->GetProperty()->GetScalarOpacity());
    this->Deform->SetSubdivision(2);
    ConfigureMapper(this->Mapper, this->Deform);
    this->Volume = MakeVolume(this->Mapper);
  }
};

/// Looks at centre from the given azimuth and elevation (degrees) about
/// the +z axis, from the -y side, up = +z; frames the renderer's visible
/// props and zooms by zoom.
inline void Orbit(
  vtkRenderer* renderer, const double centre[3], double azimuth, double elevation, double zoom)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(centre[0], centre[1] - 1.0, centre[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(zoom);
  renderer->ResetCameraClippingRange();
}

/// Looks at the phantom's centre (Orbit, zoom 1.25).
inline void LookAt(
  vtkRenderer* renderer, vtkPeelPhantomSource* phantom, double azimuth, double elevation)
{
  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  Orbit(renderer, c, azimuth, elevation, 1.25);
}

/// The window's pixels (RGB) after a render.
inline vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// The window's pixels with only this volume in the renderer.
inline vtkSmartPointer<vtkImageData> GrabAlone(
  vtkRenderer* renderer, vtkRenderWindow* window, vtkVolume* volume)
{
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  return Grab(window);
}

/// Pixel statistics of the difference of two RGB images of one size.
struct Difference
{
  double RMSE = 0.0;        // over all channels, 8-bit units
  int Max = 0;              // largest channel difference
  double DiffFraction = 0.; // pixels with any difference
  double BlockRMSE = 0.0;   // RMSE of the 8x8-block means: where things are
  bool Valid = false;
};

inline Difference Compare(vtkImageData* a, vtkImageData* b)
{
  Difference d;
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues() ||
    pa->GetNumberOfComponents() != pb->GetNumberOfComponents())
  {
    return d;
  }
  const int nc = pa->GetNumberOfComponents();
  const vtkIdType pixels = pa->GetNumberOfTuples();
  double sum = 0.0;
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    bool any = false;
    for (int c = 0; c < nc; ++c)
    {
      const int delta = std::abs(int(pa->GetValue(i * nc + c)) - int(pb->GetValue(i * nc + c)));
      sum += double(delta) * delta;
      d.Max = std::max(d.Max, delta);
      any = any || delta != 0;
    }
    differing += any;
  }
  d.RMSE = std::sqrt(sum / (double(pixels) * nc));
  d.DiffFraction = double(differing) / pixels;
  int dims[3];
  a->GetDimensions(dims);
  const int block = 8;
  double blockSum = 0.0;
  int blocks = 0;
  for (int by = 0; by + block <= dims[1]; by += block)
  {
    for (int bx = 0; bx + block <= dims[0]; bx += block)
    {
      for (int c = 0; c < nc; ++c)
      {
        double mean = 0.0;
        for (int y = by; y < by + block; ++y)
        {
          for (int x = bx; x < bx + block; ++x)
          {
            const vtkIdType i = (x + static_cast<vtkIdType>(y) * dims[0]) * nc + c;
            mean += int(pa->GetValue(i)) - int(pb->GetValue(i));
          }
        }
        mean /= block * block;
        blockSum += mean * mean;
        ++blocks;
      }
    }
  }
  d.BlockRMSE = blocks ? std::sqrt(blockSum / blocks) : 0.0;
  d.Valid = true;
  return d;
}

/// Writes an image as PNG into $PEEL_EXTREME_DUMP (for looking at a case).
inline void Dump(vtkImageData* image, const std::string& name)
{
  const char* folder = std::getenv("PEEL_EXTREME_DUMP");
  if (!folder)
  {
    return;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((std::string(folder) + "/" + name + ".png").c_str());
  writer->Write();
}

/// Counts pixels that differ from the background colour (8-bit RGB).
inline vtkIdType CountForeground(vtkImageData* image, const unsigned char background[3])
{
  auto* p = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  vtkIdType count = 0;
  for (vtkIdType i = 0; p && i < p->GetNumberOfTuples(); ++i)
  {
    count += p->GetValue(3 * i) != background[0] || p->GetValue(3 * i + 1) != background[1] ||
      p->GetValue(3 * i + 2) != background[2];
  }
  return count;
}
}

#endif
