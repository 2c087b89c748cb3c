// What VTK's ray caster cannot draw at all is said once by the peel mapper,
// until it changes, and nothing is drawn (VTK says each of these on every
// frame, or never finishes the frame):
//  - no input (no pipeline error either), an empty image, an image without
//    scalars, VTK_CHAR scalars, three dependent components, fewer values than
//    points, cell scalars on a 2D image, a zero spacing (the stock frame
//    never finishes), a singular direction matrix (the stock mapper draws
//    nothing, and says nothing);
//  - a 2D image seen exactly along its flat axis by a parallel camera (the
//    frame the stock ray caster never finishes): refused, and rendered as
//    the stock mapper renders it as soon as the camera turns by a
//    thousandth of a degree;
//  - a mask input on another extent (read out of bounds), and a label-map
//    mask given after a frame (a crash in VTK's ray caster) draws;
//  - slice blending without a plane as the slice function (none, or a
//    sphere: VTK's ray caster's shader does not compile), then with one;
//    slice blending of two independent components (does not compile
//    either, nor does a 2D transfer function on them),
//    then of two dependent ones.
// Each case renders three times with one message, finite pixels and the
// input unchanged; a good input afterwards draws with no message, and the
// problem, brought back, is said again.
#include "PeelMessageCapture.h"
#include "PeelTestCheck.h"
#include "PeelTestExtreme.h"
#include "PeelTestScene.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkFloatArray.h"
#include "vtkLogger.h"
#include "vtkPlane.h"
#include "vtkShortArray.h"
#include "vtkSphere.h"

#include <string>

namespace
{
using peeltest::Check;

/// A ball of 200 in 50 in 0 on any grid, short scalars (none: no scalars).
vtkSmartPointer<vtkImageData> Ball(int nx, int ny, int nz, bool scalars = true)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  if (!scalars)
  {
    return image;
  }
  vtkNew<vtkShortArray> values;
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  const int dims[3] = { nx, ny, nz };
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    const int ijk[3] = { static_cast<int>(id % nx), static_cast<int>((id / nx) % ny),
      static_cast<int>(id / (static_cast<vtkIdType>(nx) * ny)) };
    double r = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double c = 0.5 * (dims[a] - 1), h = std::max(0.5 * dims[a], 1.0);
      r += (ijk[a] - c) * (ijk[a] - c) / (h * h);
    }
    values->SetValue(id, r < 0.3 ? 200 : r < 0.9 ? 50 : 0);
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

uint64_t Hash(vtkImageData* image)
{
  return peeltest::HashScalars(image) ^ peeltest::HashBytes(image->GetCellData()->GetScalars());
}

struct Rig
{
  vtkNew<vtkPeelVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkPeel> Peel;
  Rig()
  {
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(0.5);
    this->Mapper->SetPeel(this->Peel);
    this->Peel->SetSurfacePoint(8.0, 8.0, 15.0);
    this->Peel->SetNormal(0.0, 0.0, 1.0);
    this->Peel->SetHalfExtents(5.0, 5.0, 5.0);
    this->Peel->SetDepth(4.0);
    this->Peel->SetAngle(100.0);
    this->Volume = peeltest::MakeVolume(this->Mapper);
    this->Renderer->AddVolume(this->Volume);
    peeltest::ConfigureWindow(this->Window, this->Renderer, 64, 64);
  }
  /// Renders three times; returns how many messages came and checks pixels.
  int Render(peeltest::MessageCapture* capture, const std::string& what)
  {
    capture->Messages.clear();
    for (int i = 0; i < 3; ++i)
    {
      this->Window->Render();
    }
    Check(peeltest::FinitePixels(this->Window), what + ": finite pixels");
    return static_cast<int>(capture->Messages.size());
  }
  vtkIdType Foreground()
  {
    const unsigned char background[3] = { 26, 26, 38 };

    return peeltest::CountForeground(peeltest::Grab(this->Window), background);
  }
};

std::string All(peeltest::MessageCapture* capture)
{
  std::string all;
  for (const std::string& m : capture->Messages)
  {
    all += m + " | ";
  }
  return all;
}

/// image is the bad input (null: none); problem is what the message says.
void Case(peeltest::MessageCapture* capture, const std::string& what, vtkImageData* image,
  const std::string& problem, bool dependent = false)
{
  Rig rig;
  rig.Volume->GetProperty()->SetIndependentComponents(!dependent);
  const uint64_t before = image ? Hash(image) : 0;
  if (image)
  {
    rig.Mapper->SetInputData(image);
  }
  rig.Renderer->GetActiveCamera()->SetPosition(8.0, -40.0, 40.0);
  rig.Renderer->GetActiveCamera()->SetFocalPoint(8.0, 8.0, 8.0);
  const int n = rig.Render(capture, what);
  Check(n == 1 && capture->Count(problem) == 1 && capture->Count("vtkPeelVolumeMapper") == 1,
    what + ": one message over three frames, naming the problem (" + All(capture) + ")");
  Check(rig.Foreground() == 0, what + ": nothing is drawn");
  if (image)
  {
    Check(Hash(image) == before, what + ": the input is unchanged");
  }
  // A good input draws with no message; the problem brought back is said
  // again, once.
  auto good = Ball(16, 16, 16);
  rig.Mapper->SetInputData(good);
  rig.Volume->GetProperty()->SetIndependentComponents(1);
  rig.Renderer->ResetCamera();
  const int goodMessages = rig.Render(capture, what + ", then a good input");
  Check(goodMessages == 0 && rig.Foreground() > 0,
    what + ", then a good input: drawn with no message (" + All(capture) + ")");
  if (image)
  {
    rig.Mapper->SetInputData(image);
    rig.Volume->GetProperty()->SetIndependentComponents(!dependent);
    rig.Render(capture, what + " again");
    Check(capture->Count(problem) == 1, what + " again: said once more (" + All(capture) + ")");
  }
}

void FlatParallel(peeltest::MessageCapture* capture)
{
  // No peel: the stock ray caster's own path, which is the one that hangs.
  Rig rig;
  rig.Mapper->RemoveAllPeels();
  auto flat = Ball(16, 12, 1);
  rig.Mapper->SetInputData(flat);
  vtkCamera* camera = rig.Renderer->GetActiveCamera();
  camera->SetPosition(7.5, 5.5, 40.0);
  camera->SetFocalPoint(7.5, 5.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelProjection(1);
  camera->SetParallelScale(10.0);
  const std::string problem = "seen exactly along its flat axis by a parallel camera";
  rig.Render(capture, "flat, parallel, along the axis");
  Check(capture->Messages.size() == 1 && capture->Count(problem) == 1,
    "a 2D image exactly along its flat axis, parallel: one message (" + All(capture) + ")");
  Check(rig.Foreground() == 0, "a 2D image exactly along its flat axis, parallel: nothing drawn");
  // A thousandth of a degree off: the frame finishes, with no message, and
  // is the stock mapper's (which draws nothing of a slab of no thickness
  // seen nearly face-on by a parallel camera).
  camera->Elevation(1e-3);
  camera->OrthogonalizeViewUp();
  const int offMessages = rig.Render(capture, "flat, parallel, 1e-3 degree off");
  Check(offMessages == 0,
    "a 2D image 1e-3 degree off its flat axis, parallel: no message (" + All(capture) + ")");
  auto peeled = peeltest::Grab(rig.Window);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stockMapper;
  stockMapper->SetInputData(flat);
  stockMapper->SetAutoAdjustSampleDistances(0);
  stockMapper->SetSampleDistance(0.5);
  auto stockVolume = peeltest::MakeVolume(stockMapper);
  auto stock = peeltest::GrabAlone(rig.Renderer, rig.Window, stockVolume);
  Check(peeltest::Compare(peeled, stock).Max == 0,
    "a 2D image 1e-3 degree off its flat axis, parallel: the stock mapper's image");
  rig.Renderer->RemoveAllViewProps();
  rig.Renderer->AddVolume(rig.Volume);
  camera->SetPosition(7.5, 5.5, 40.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  rig.Render(capture, "flat, parallel, along the axis again");
  Check(capture->Count(problem) == 1, "along the flat axis again: said once more");
  // A perspective camera there draws (the stock ray caster finishes it).
  camera->SetParallelProjection(0);
  const int perspectiveMessages = rig.Render(capture, "flat, perspective");
  Check(perspectiveMessages == 0 && rig.Foreground() > 0,
    "a 2D image along its flat axis, perspective: drawn with no message (" + All(capture) + ")");
}
}

// The mask input: on another extent VTK's ray caster reads it out of bounds
// (a crash): said once, nothing drawn, the mask unchanged; a mask on the
// input's extent then draws. A label-map mask given after a frame (whose
// tables VTK's ray caster sets up only when it initialises its resources:
// a crash) draws too.
void MaskCases(peeltest::MessageCapture* capture)
{
  Rig rig;
  auto volume = Ball(16, 16, 16);
  rig.Mapper->SetInputData(volume);
  rig.Renderer->ResetCamera();
  rig.Render(capture, "before a mask");
  auto wrong = Ball(19, 16, 16);
  const uint64_t before = Hash(wrong);
  rig.Mapper->SetMaskInput(wrong);
  rig.Mapper->SetMaskTypeToBinary();
  const int n = rig.Render(capture, "a mask on another extent");
  Check(n == 1 && capture->Count("mask input (SetMaskInput) must have point scalars") == 1,
    "a mask on another extent: one message naming the problem (" + All(capture) + ")");
  Check(rig.Foreground() == 0 && Hash(wrong) == before,
    "a mask on another extent: nothing drawn, the mask unchanged");
  auto good = Ball(16, 16, 16);
  rig.Mapper->SetMaskInput(good);
  Check(rig.Render(capture, "a mask on the input's extent") == 0 && rig.Foreground() > 0,
    "a mask on the input's extent: drawn with no message (" + All(capture) + ")");
  rig.Mapper->SetMaskTypeToLabelMap();
  rig.Render(capture, "a label map after a frame");
  Check(rig.Foreground() > 0, "a label-map mask after a frame: drawn, no crash");
}

// Slice blending without a plane (no slice function, or a sphere): VTK's
// ray caster cannot compile its shader (it declares the intersection only
// for a plane): said once, nothing drawn; with a plane, drawn.
void SliceCases(peeltest::MessageCapture* capture)
{
  Rig rig;
  rig.Mapper->SetInputData(Ball(16, 16, 16));
  rig.Mapper->SetBlendModeToSlice();
  rig.Renderer->ResetCamera();
  vtkVolumeProperty* property = rig.Volume->GetProperty();
  int n = rig.Render(capture, "slice blending without a slice function");
  Check(n == 1 && capture->Count("needs a vtkPlane as the volume property's slice function") == 1 &&
      capture->Count("it has none") == 1 && rig.Foreground() == 0,
    "slice blending without a slice function: one message, nothing drawn (" + All(capture) + ")");
  vtkNew<vtkSphere> sphere;
  property->SetSliceFunction(sphere);
  n = rig.Render(capture, "slice blending with a sphere");
  Check(n == 1 && capture->Count("it has a vtkSphere") == 1 && rig.Foreground() == 0,
    "slice blending with a sphere: one message, nothing drawn (" + All(capture) + ")");
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(8.0, 8.0, 8.0);
  plane->SetNormal(0.0, 0.0, 1.0); // facing the camera
  property->SetSliceFunction(plane);
  Check(rig.Render(capture, "slice blending with a plane") == 0 && rig.Foreground() > 0,
    "slice blending with a plane: drawn with no message (" + All(capture) + ")");
  // Two independent components: VTK's ray caster's slice looks up one
  // component's opacity and colour, and its shader does not compile.
  auto two = Ball(16, 16, 16, false);
  vtkNew<vtkFloatArray> twoValues;
  twoValues->SetNumberOfComponents(2);
  twoValues->SetNumberOfTuples(two->GetNumberOfPoints());
  twoValues->Fill(200.0);
  two->GetPointData()->SetScalars(twoValues);
  rig.Mapper->SetInputData(two);
  n = rig.Render(capture, "slice blending of two independent components");
  Check(n == 1 && capture->Count("Slice blending of 2 independent components") == 1 &&
      rig.Foreground() == 0,
    "slice blending of two independent components: one message, nothing drawn (" + All(capture) +
      ")");
  // Nor does a 2D transfer function on independent components.
  rig.Mapper->SetBlendModeToComposite();
  const double range[2] = { 0.0, 255.0 };
  vtkPeelTransferFunctionPresets::ApplyPhantom2D(property, range);
  property->SetTransferFunction2D(1, property->GetTransferFunction2D(0));
  n = rig.Render(capture, "a 2D transfer function on two independent components");
  Check(n == 1 && capture->Count("A 2D transfer function on 2 independent components: VTK ") == 1 &&
      rig.Foreground() == 0,
    "a 2D transfer function on two independent components: one message, nothing drawn (" +
      All(capture) + ")");
  property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  rig.Mapper->SetBlendModeToSlice();
  property->IndependentComponentsOff();
  Check(
    rig.Render(capture, "slice blending of two dependent components") == 0 && rig.Foreground() > 0,
    "slice blending of two dependent components: drawn with no message (" + All(capture) + ")");
}

int TestPeelVolumeMapperDrawProblems(int, char*[])
{
  vtkNew<peeltest::MessageCapture> capture;
  vtkOutputWindow::SetInstance(capture);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  Case(capture, "no input", nullptr, "has no input");
  Check(capture->Count("0 connections") == 0, "no input: no pipeline error");
  vtkNew<vtkImageData> empty;
  Case(capture, "an empty image", empty, "no point or cell scalars");
  Case(capture, "no scalars", Ball(8, 8, 8, false), "no point or cell scalars");

  auto chars = Ball(8, 8, 8, false);
  vtkNew<vtkCharArray> charValues;
  charValues->SetNumberOfTuples(chars->GetNumberOfPoints());
  charValues->Fill(1);
  chars->GetPointData()->SetScalars(charValues);
  Case(capture, "VTK_CHAR scalars", chars, "of type char");

  auto three = Ball(8, 8, 8, false);
  vtkNew<vtkFloatArray> threeValues;
  threeValues->SetNumberOfComponents(3);
  threeValues->SetNumberOfTuples(three->GetNumberOfPoints());
  threeValues->Fill(1.0);
  three->GetPointData()->SetScalars(threeValues);
  Case(capture, "three dependent components", three, "3 components", true);

  auto fewer = Ball(8, 8, 8);
  fewer->GetPointData()->GetScalars()->SetNumberOfTuples(100);
  Case(capture, "fewer values than points", fewer, "100 values for 512 points");

  auto cells = Ball(1, 8, 12, false);
  vtkNew<vtkFloatArray> cellValues;
  cellValues->SetNumberOfTuples(cells->GetNumberOfCells());
  cellValues->Fill(100.0);
  cells->GetCellData()->SetScalars(cellValues);
  Case(capture, "cell scalars on a 2D image", cells, "cell scalars on a 2D image (1x8x12 points)");
  Check(capture->Count("Capabilities check") == 0, "cell scalars on a 2D image: no texture error");

  auto flatStep = Ball(8, 8, 8);
  flatStep->SetSpacing(1.0, 1.0, 0.0);
  Case(capture, "a zero spacing", flatStep, "spacing is (1, 1, 0)");

  auto flattened = Ball(8, 8, 8);
  flattened->SetDirectionMatrix(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0);
  Case(capture, "a singular direction matrix", flattened, "direction matrix is singular");

  FlatParallel(capture);
  MaskCases(capture);
  SliceCases(capture);

  vtkOutputWindow::SetInstance(nullptr);
  return peeltest::Result();
}
