// The executor of the API-sequence fuzzer: the objects a sequence makes, in
// slots, and one step line applied to them. A step whose slots are empty is
// skipped. Stock VTK 9.1 defects are kept out here (docs/RELIABILITY.md).
#ifndef PeelApiFuzzWorld_h
#define PeelApiFuzzWorld_h

#include "PeelApiFuzzGenerator.h"
#include "PeelApiFuzzInputs.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkContourValues.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelFeaturePlacement.h"
#include "vtkPeelPicker.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPeelWidget.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSphere.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <map>
#include <set>

namespace peelfuzz
{
struct VolumeSlot
{
  vtkSmartPointer<vtkPeelVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  int RenderedComponents = 0; // components of the input last rendered, 0 before
};

struct WindowSlot
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkPeelRepresentation> Representation;
  vtkSmartPointer<vtkPeelWidget> Widget;
  vtkSmartPointer<vtkPeelFeaturePlacement> Placement;
  std::set<std::string> LastMessages;
};

/// Counts of a run.
struct Figures
{
  long long Steps = 0, Skipped = 0, Renders = 0, Messages = 0;
};

class World
{
public:
  /// pool: windows kept across the sequences of one process (a new GL
  /// context per sequence would cost more than its steps).
  World(CaptureWindow* capture, Figures& figures, vtkSmartPointer<vtkRenderWindow>* pool)
    : Capture(capture)
    , Counts(figures)
    , Pool(pool)
  {
  }

  /// Applies one step; throws Failure when a check after a render fails.
  void Execute(const std::string& line)
  {
    const Tokens t(line);
    if (t.Size() == 0 || t.S(0)[0] == '#')
    {
      return;
    }
    ++this->Counts.Steps;
    const std::string& what = t.S(0);
    if (what == "render")
    {
      this->Render(t.I(1), std::max(1, std::min(t.I(2), 5)));
      return;
    }
    this->Changed = true;
    bool done = true;
    if (what == "image")
      done = this->ImageStep(t);
    else if (what == "mask")
      done = this->MaskStep(t);
    else if (what == "peel")
      done = this->PeelStep(t);
    else if (what == "vol")
      done = this->VolumeStep(t);
    else if (what == "win")
      done = this->WindowStep(t);
    else if (what == "rep")
      done = this->WidgetStep(t);
    else if (what == "pick")
      done = this->PickStep(t);
    else if (what == "deform")
      done = this->DeformStep(t);
    else if (what == "place")
      done = this->PlaceStep(t);
    else
      throw Failure{ "unknown step: " + line };
    if (!done)
    {
      ++this->Counts.Skipped;
    }
  }

  /// The inputs are as they were made.
  void CheckInputs()
  {
    for (const auto& input : this->Inputs)
    {
      if (HashInput(input.first) != input.second)
      {
        throw Failure{ "an input was modified" };
      }
    }
  }

private:
  vtkImageData* Image(int i) { return i >= 0 && i < ImageSlots ? this->Images[i].Get() : nullptr; }
  vtkPeel* Peel(int i) { return i >= 0 && i < PeelSlots ? this->Peels[i].Get() : nullptr; }
  VolumeSlot* Volume(int i)
  {
    return i >= 0 && i < VolumeSlots && this->Volumes[i].Mapper ? &this->Volumes[i] : nullptr;
  }
  WindowSlot* Window(int i)
  {
    return i >= 0 && i < WindowSlots && this->Windows[i].Window ? &this->Windows[i] : nullptr;
  }

  void Keep(int slot, vtkSmartPointer<vtkImageData> image)
  {
    this->Images[slot] = image;
    this->Inputs[image] = HashInput(image);
  }

  void Render(int w, int count)
  {
    WindowSlot* slot = this->Window(w);
    if (!slot)
    {
      ++this->Counts.Skipped;
      return;
    }
    for (int i = 0; i < count; ++i)
    {
      this->Capture->Messages.clear();
      slot->Window->Render();
      ++this->Counts.Renders;
      const std::set<std::string> messages(
        this->Capture->Messages.begin(), this->Capture->Messages.end());
      this->Counts.Messages += static_cast<long long>(this->Capture->Messages.size());
      // A render with nothing changed since the previous render of the same
      // window says nothing that render said.
      if (!this->Changed && this->LastRendered == w)
      {
        for (const std::string& m : messages)
        {
          if (slot->LastMessages.count(m))
          {
            throw Failure{ "a message repeated on a render with nothing changed: " + m };
          }
        }
      }
      slot->LastMessages = messages;
      this->Changed = false;
      this->LastRendered = w;
      const std::string pixels = CheckPixels(slot->Window);
      if (!pixels.empty())
      {
        throw Failure{ pixels };
      }
      this->CheckInputs();
      for (VolumeSlot& v : this->Volumes)
      {
        if (v.Mapper && v.Mapper->GetInput())
        {
          vtkDataArray* s = v.Mapper->GetInput()->GetPointData()->GetScalars();
          v.RenderedComponents = s ? s->GetNumberOfComponents() : v.RenderedComponents;
        }
      }
    }
  }

  bool ImageStep(const Tokens& t)
  {
    const int slot = t.I(1);
    if (slot < 0 || slot >= ImageSlots)
      return false;
    // The generator draws up to 20 points an axis; replayed files go higher.
    auto clampSize = [](int n) { return std::max(0, std::min(n, 400)); };
    this->Keep(slot,
      MakeImage(t.S(2), clampSize(t.I(3)), clampSize(t.I(4)), clampSize(t.I(5)), t.D(6), t.S(7)));
    return true;
  }

  bool MaskStep(const Tokens& t)
  {
    const int slot = t.I(1);
    if (slot < 0 || slot >= ImageSlots)
      return false;
    this->Keep(slot, MakeMask(this->Image(t.I(2)), t.S(3)));
    return true;
  }

  bool PeelStep(const Tokens& t)
  {
    const int p = t.I(1);
    if (p < 0 || p >= PeelSlots)
      return false;
    const std::string& op = t.S(2);
    if (op == "new")
    {
      this->Peels[p] = vtkSmartPointer<vtkPeel>::New();
      return true;
    }
    vtkPeel* peel = this->Peel(p);
    if (!peel)
      return false;
    if (op == "SetAngle")
      peel->SetAngle(t.D(3));
    else if (op == "SetTemplateResolution")
      peel->SetTemplateResolution(t.I(3), t.I(4), t.I(5));
    else if (op == "SetThesisRegions")
      peel->SetThesisRegions(t.I(3) != 0);
    else if (op == "SetTemplateType")
      peel->SetTemplateType(t.I(3));
    else if (op == "SetCurlFraction")
      peel->SetCurlFraction(t.D(3));
    else if (op == "SetSurfacePoint")
      peel->SetSurfacePoint(t.D(3), t.D(4), t.D(5));
    else if (op == "SetNormal")
      peel->SetNormal(t.D(3), t.D(4), t.D(5));
    else if (op == "SetHalfExtents")
      peel->SetHalfExtents(t.D(3), t.D(4), t.D(5));
    else if (op == "SetDepth")
      peel->SetDepth(t.D(3));
    else if (op == "SetOrientationMode")
      peel->SetOrientationMode(t.I(3));
    else if (op == "SetTemplateMatrix")
    {
      // A scaled, translated matrix (scale s, translation o on every axis).
      vtkNew<vtkMatrix4x4> m;
      for (int a = 0; a < 3; ++a)
      {
        m->SetElement(a, a, t.D(3));
        m->SetElement(a, 3, t.D(4));
      }
      peel->SetTemplateMatrix(m);
    }
    else if (op == "SetBoxPosition")
      peel->SetBoxPosition(t.D(3), t.D(4), t.D(5));
    else if (op == "SetBoxRotation")
      peel->SetBoxRotation(t.D(3), t.D(4), t.D(5));
    else if (op == "SetBoxScale")
      peel->SetBoxScale(t.D(3), t.D(4), t.D(5));
    else if (op == "place")
    {
      // On a 16^3 phantom's surface, facing one of six directions.
      static const double n[6][3] = { { 0, 0, 1 }, { 0, 0, -1 }, { 1, 0, 0 }, { -1, 0, 0 },
        { 0, 1, 0 }, { 0.6, -0.6, 0.5 } };
      const double* d = n[std::max(0, std::min(t.I(3), 5))];
      peel->SetSurfacePoint(7.5 + 6 * d[0], 7.5 + 6 * d[1], 7.5 + 6 * d[2]);
      peel->SetNormal(d[0], d[1], d[2]);
      peel->SetHalfExtents(3.0, 2.5, 3.0);
      peel->SetDepth(2.0);
    }
    else
      throw Failure{ "unknown peel step: " + op };
    return true;
  }

  bool VolumeStep(const Tokens& t)
  {
    const int v = t.I(1);
    if (v < 0 || v >= VolumeSlots)
      return false;
    const std::string& op = t.S(2);
    if (op == "new")
    {
      VolumeSlot& slot = this->Volumes[v];
      for (WindowSlot& w : this->Windows)
      {
        if (w.Renderer && slot.Volume)
          w.Renderer->RemoveVolume(slot.Volume);
      }
      slot.Mapper = vtkSmartPointer<vtkPeelVolumeMapper>::New();
      slot.Mapper->SetAutoAdjustSampleDistances(0);
      slot.Mapper->SetSampleDistance(0.5);
      slot.Volume = vtkSmartPointer<vtkVolume>::New();
      vtkNew<vtkVolumeProperty> property;
      vtkPeelTransferFunctionPresets::ApplyPhantom(property);
      slot.Volume->SetProperty(property);
      slot.Volume->SetMapper(slot.Mapper);
      slot.RenderedComponents = 0;
      return true;
    }
    VolumeSlot* slot = this->Volume(v);
    if (!slot)
      return false;
    vtkPeelVolumeMapper* m = slot->Mapper;
    vtkVolumeProperty* property = slot->Volume->GetProperty();
    if (op == "input")
    {
      vtkImageData* image = this->Image(t.I(3));
      if (!image)
        return false;
      // Stock VTK 9.1: a mapper that rendered one number of components
      // crashes on another (docs/RELIABILITY.md).
      vtkDataArray* s = image->GetPointData()->GetScalars();
      const int components = s ? s->GetNumberOfComponents() : 0;
      if (slot->RenderedComponents && components && components != slot->RenderedComponents)
        return false;
      m->SetInputData(image);
    }
    else if (op == "AddPeel" || op == "RemovePeel" || op == "SetPeel")
    {
      vtkPeel* peel = this->Peel(t.I(3));
      if (!peel)
        return false;
      if (op == "AddPeel")
        m->AddPeel(peel);
      else if (op == "RemovePeel")
        m->RemovePeel(peel);
      else
        m->SetPeel(peel);
    }
    else if (op == "RemoveAllPeels")
      m->RemoveAllPeels();
    else if (op == "SetPeelEnabled")
      m->SetPeelEnabled(t.I(3) != 0);
    else if (op == "SetSamplingMode")
      m->SetSamplingMode(t.I(3));
    else if (op == "SetSmoothRegions")
      m->SetSmoothRegions(t.I(3) != 0);
    else if (op == "SetAlignment")
      m->SetAlignment(t.I(3));
    else if (op == "SetFeatureMask")
      m->SetFeatureMask(this->Image(t.I(3)));
    else if (op == "SetFeatureLabel")
      m->SetFeatureLabel(t.I(3));
    else if (op == "SetEmptyValue")
      m->SetEmptyValue(t.D(3));
    else if (op == "PeeledTF")
    {
      vtkNew<vtkColorTransferFunction> color;
      vtkNew<vtkPiecewiseFunction> opacity;
      vtkPeelTransferFunctionPresets::FillPhantomPeeled(color, opacity);
      if (t.S(3) == "opaque" || t.S(3) == "transparent")
      {
        opacity->RemoveAllPoints();
        opacity->AddPoint(0.0, t.S(3) == "opaque" ? 1.0 : 0.0);
        opacity->AddPoint(255.0, t.S(3) == "opaque" ? 1.0 : 0.0);
      }
      const bool none = t.S(3) == "none";
      m->SetPeeledColor(none ? nullptr : color.Get());
      m->SetPeeledScalarOpacity(none ? nullptr : opacity.Get());
    }
    else if (op == "shade")
      property->SetShade(t.I(3));
    else if (op == "gradientopacity")
    {
      if (t.I(3))
      {
        vtkNew<vtkPiecewiseFunction> g;
        g->AddPoint(0.0, 0.2);
        g->AddPoint(40.0, 1.0);
        property->SetGradientOpacity(g);
      }
      property->SetDisableGradientOpacity(t.I(3) == 0);
    }
    else if (op == "blend")
      m->SetBlendMode(t.I(3));
    else if (op == "jitter")
      m->SetUseJittering(t.I(3));
    else if (op == "slice")
    {
      if (t.S(3) == "plane")
      {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(t.D(4), t.D(5), t.D(6));
        plane->SetNormal(t.D(7), t.D(8), t.D(9));
        property->SetSliceFunction(plane);
      }
      else if (t.S(3) == "sphere")
      {
        vtkNew<vtkSphere> sphere;
        sphere->SetCenter(t.D(4), t.D(5), t.D(6));
        property->SetSliceFunction(sphere);
      }
      else
      {
        property->SetSliceFunction(nullptr);
      }
    }
    else if (op == "iso")
    {
      const int count = std::max(0, std::min(t.I(3), 3));
      property->GetIsoSurfaceValues()->SetNumberOfContours(count);
      for (int i = 0; i < count; ++i)
      {
        property->GetIsoSurfaceValues()->SetValue(i, t.D(4 + i));
      }
    }
    else if (op == "components")
    {
      // How several components are read: independent (each with a
      // function and a weight, component 1 weighted by the step) or
      // dependent (LA, RGBA).
      property->SetIndependentComponents(t.S(3) == "independent");
      property->SetComponentWeight(1, t.D(4));
      property->SetScalarOpacity(1, property->GetScalarOpacity(0));
    }
    else if (op == "tf2d")
    {
      const std::string& kind = t.S(3);
      m->SetTransfer2DYAxisArray(kind == "yaxis" ? "Density" : nullptr);
      Apply2DTable(property, kind);
      property->SetTransferFunctionMode(
        kind == "off" ? vtkVolumeProperty::TF_1D : vtkVolumeProperty::TF_2D);
    }
    else if (op == "mask")
    {
      // The mapper's mask input: an image slot (-1: none), binary (0) or a
      // label map (1).
      m->SetMaskInput(this->Image(t.I(3)));
      m->SetMaskType(t.I(4) ? vtkGPUVolumeRayCastMapper::LabelMapMaskType
                            : vtkGPUVolumeRayCastMapper::BinaryMaskType);
    }
    else if (op == "preset")
    {
      if (t.S(3) == "mri")
        vtkPeelTransferFunctionPresets::ApplyMRI(property, 0.0, 255.0);
      else
        vtkPeelTransferFunctionPresets::ApplyPhantom(property);
    }
    else if (op == "position")
      slot->Volume->SetPosition(t.D(3), t.D(4), t.D(5));
    else
      throw Failure{ "unknown vol step: " + op };
    return true;
  }

  bool WindowStep(const Tokens& t)
  {
    const int w = t.I(1);
    if (w < 0 || w >= WindowSlots)
      return false;
    const std::string& op = t.S(2);
    if (op == "new")
    {
      WindowSlot& slot = this->Windows[w];
      slot = WindowSlot();
      if (!this->Pool[w])
      {
        this->Pool[w] = vtkSmartPointer<vtkRenderWindow>::New();
      }
      slot.Window = this->Pool[w];
      // Removing a renderer releases its props' graphics resources.
      while (vtkRenderer* old = slot.Window->GetRenderers()->GetFirstRenderer())
      {
        slot.Window->RemoveRenderer(old);
      }
      slot.Renderer = vtkSmartPointer<vtkRenderer>::New();
      slot.Window->SetOffScreenRendering(1);
      slot.Window->SetSize(64, 64);
      slot.Window->AddRenderer(slot.Renderer);
      return true;
    }
    WindowSlot* slot = this->Window(w);
    if (!slot)
      return false;
    vtkCamera* camera = slot->Renderer->GetActiveCamera();
    if (op == "add" || op == "remove")
    {
      VolumeSlot* v = this->Volume(t.I(3));
      if (!v)
        return false;
      if (op == "add")
        slot->Renderer->AddVolume(v->Volume);
      else
        slot->Renderer->RemoveVolume(v->Volume);
    }
    else if (op == "size")
      slot->Window->SetSize(std::max(1, std::min(t.I(3), 256)), std::max(1, std::min(t.I(4), 256)));
    else if (op == "release")
    {
      // The props' resources, as a renderer releases them: the window's
      // own ReleaseGraphicsResources leaves stock VTK 9.1 warning on every
      // later frame (docs/RELIABILITY.md); "releasewindow" does that.
      vtkPropCollection* props = slot->Renderer->GetViewProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp())
        prop->ReleaseGraphicsResources(slot->Window);
    }
    else if (op == "releasewindow")
      slot->Window->ReleaseGraphicsResources(slot->Window);
    else if (op == "finalize")
      slot->Window->Finalize();
    else if (op == "azimuth")
      camera->Azimuth(t.D(3));
    else if (op == "elevation")
    {
      camera->Elevation(t.D(3));
      camera->OrthogonalizeViewUp();
    }
    else if (op == "zoom")
      camera->Zoom(t.D(3));
    else if (op == "parallel")
      camera->SetParallelProjection(t.I(3));
    else if (op == "clip")
      slot->Renderer->ResetCameraClippingRange();
    else if (op == "light")
    {
      // The lights the ray caster reads (and, from VTK 9.2 on, rebuilds
      // for): the mapper puts steady copies in their place while it draws.
      vtkNew<vtkLight> light;
      const std::string& kind = t.S(3);
      if (kind == "headlight")
        light->SetLightTypeToHeadlight();
      else if (kind == "camera")
        light->SetLightTypeToCameraLight();
      else
      {
        light->SetLightTypeToSceneLight();
        light->SetPosition(-50.0, -80.0, 60.0);
        light->SetPositional(kind == "positional");
        light->SetConeAngle(35.0);
      }
      light->SetIntensity(t.D(4));
      slot->Renderer->AddLight(light);
    }
    else if (op == "nolights")
      slot->Renderer->RemoveAllLights();
    else if (op == "follow")
      slot->Renderer->SetLightFollowCamera(t.I(3));
    else if (op == "reset")
      slot->Renderer->ResetCamera();
    else
      throw Failure{ "unknown win step: " + op };
    return true;
  }

  // Widgets, picks, the deform filter and the placement:
  // PeelApiFuzzWidgetSteps.h.
  bool WidgetStep(const Tokens& t);
  bool PickStep(const Tokens& t);
  bool DeformStep(const Tokens& t);
  bool PlaceStep(const Tokens& t);

  CaptureWindow* Capture;
  Figures& Counts;
  vtkSmartPointer<vtkRenderWindow>* Pool;
  vtkSmartPointer<vtkImageData> Images[ImageSlots];
  vtkSmartPointer<vtkPeel> Peels[PeelSlots];
  VolumeSlot Volumes[VolumeSlots];
  WindowSlot Windows[WindowSlots];
  std::map<vtkSmartPointer<vtkImageData>, uint64_t> Inputs;
  vtkNew<vtkPeelPicker> Picker;
  bool Changed = true;
  int LastRendered = -1;
};
}

#include "PeelApiFuzzWidgetSteps.h"

#endif
