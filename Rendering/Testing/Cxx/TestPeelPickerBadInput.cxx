// vtkPeelPicker on images VTK's volume picker cannot sample: no scalars,
// cell scalars only, fewer values than points, an empty image, a zero
// spacing; with the peel mapper peeling, the peel mapper without a peel and
// the stock mapper, and a non-finite pick ray. Each pick must return no
// prop, without crashing (VTK's picker segfaults in
// vtkCellPicker::ComputeVolumeOpacity on them), with one error per problem
// however often it is picked; a good image picks again afterwards. A NaN
// in the prop's matrix (VTK's picker segfaults on it too) gives no pick.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkPeelPicker.h"

#include <functional>
#include <limits>
#include <string>

namespace
{
using peeltest::Check;

int ErrorCount = 0;
void CountError(vtkObject*, unsigned long, void*, void*)
{
  ++ErrorCount;
}

vtkSmartPointer<vtkImageData> MakeImage(const std::string& defect)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(10, 10, 10);
  if (defect == "empty")
  {
    image->SetDimensions(0, 0, 0);
    return image;
  }
  if (defect == "zero spacing")
  {
    image->SetSpacing(1.0, 0.0, 1.0);
  }
  if (defect == "no scalars")
  {
    return image;
  }
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  const vtkIdType count = defect == "cell scalars" ? image->GetNumberOfCells()
    : defect == "too few values"                   ? 17
                                                   : image->GetNumberOfPoints();
  values->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    values->SetValue(i, 200.0f);
  }
  if (defect == "cell scalars")
  {
    image->GetCellData()->SetScalars(values);
  }
  else
  {
    image->GetPointData()->SetScalars(values);
  }
  return image;
}

// mapperKind: 0 the peel mapper peeling, 1 without a peel, 2 the stock mapper.
// One window serves all cases.
void Case(const std::string& defect, int mapperKind, vtkRenderer* renderer, vtkRenderWindow* window)
{
  const std::string what = defect + " (" +
    (mapperKind == 0      ? "peeled"
        : mapperKind == 1 ? "no peel"
                          : "stock mapper") +
    ")";
  vtkSmartPointer<vtkImageData> image = MakeImage(defect);
  vtkNew<vtkPeel> peel;
  peel->SetSurfacePoint(4.5, 4.5, 9.0);
  peel->SetNormal(0.0, 0.0, 1.0);
  peel->SetHalfExtents(3.0, 3.0, 3.0);
  peel->SetDepth(3.0);
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (mapperKind == 2)
  {
    mapper = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
  }
  else
  {
    auto peelMapper = vtkSmartPointer<vtkPeelVolumeMapper>::New();
    if (mapperKind == 0)
    {
      peelMapper->SetPeel(peel);
    }
    mapper = peelMapper;
  }
  mapper->SetInputData(image);
  // The mapper's own messages on these images are tested elsewhere.
  vtkNew<vtkCallbackCommand> ignore;
  mapper->AddObserver(vtkCommand::ErrorEvent, ignore);
  mapper->AddObserver(vtkCommand::WarningEvent, ignore);
  vtkSmartPointer<vtkVolume> volume = peeltest::MakeVolume(mapper);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(4.5, 4.5, 4.5);
  camera->SetPosition(4.5, 4.5, 40.0);
  if (mapperKind != 2)
  {
    window->Render();
  }

  vtkNew<vtkPeelPicker> picker;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetCallback(CountError);
  picker->AddObserver(vtkCommand::ErrorEvent, counter);
  ErrorCount = 0;
  for (int i = 0; i < 3; ++i)
  {
    picker->Pick(64, 64, 0.0, renderer);
    Check(picker->GetProp3D() == nullptr, what + ": no pick");
  }
  if (defect != "empty" && defect != "zero spacing")
  {
    // An empty or flat image has no box for the ray to meet.
    Check(ErrorCount == 1, what + ": one error for three picks, got " + std::to_string(ErrorCount));
  }

  // The same picker on a good image picks again (a pick needs no render).
  mapper->SetInputData(MakeImage("none"));
  ErrorCount = 0;
  picker->Pick(64, 64, 0.0, renderer);
  Check(picker->GetProp3D() == volume, what + ": a good image picks after the bad one");
  Check(ErrorCount == 0, what + ": no error on the good image");
}

void NonFiniteRay(vtkRenderer* renderer, vtkRenderWindow* window)
{
  vtkNew<vtkPeelVolumeMapper> mapper;
  mapper->SetInputData(MakeImage("none"));
  vtkNew<vtkPeel> peel;
  peel->SetSurfacePoint(4.5, 4.5, 9.0);
  peel->SetNormal(0.0, 0.0, 1.0);
  peel->SetHalfExtents(3.0, 3.0, 3.0);
  peel->SetDepth(3.0);
  mapper->SetPeel(peel);
  vtkSmartPointer<vtkVolume> volume = peeltest::MakeVolume(mapper);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->SetFocalPoint(4.5, 4.5, 4.5);
  renderer->GetActiveCamera()->SetPosition(4.5, 4.5, 40.0);
  window->Render();
  vtkNew<vtkPeelPicker> picker;
  // A ray with a NaN end in data space, as a NaN camera gives.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double p1[3] = { 4.5, 4.5, 40.0 }, p2[3] = { 4.5, nan, -40.0 };
  struct Access : public vtkPeelPicker
  {
    static double Intersect(vtkPeelPicker* picker, const double a[3], const double b[3],
      vtkProp3D* prop, vtkAbstractVolumeMapper* m)
    {
      return (picker->*(&Access::IntersectVolumeWithLine))(a, b, 0.0, 1.0, prop, m);
    }
  };
  vtkNew<vtkCallbackCommand> counter;
  counter->SetCallback(CountError);
  picker->AddObserver(vtkCommand::ErrorEvent, counter);
  ErrorCount = 0;
  for (int i = 0; i < 2; ++i)
  {
    Check(Access::Intersect(picker, p1, p2, volume, mapper) == VTK_DOUBLE_MAX,
      "a non-finite ray meets nothing");
  }
  Check(ErrorCount == 1, "one error for two non-finite rays, got " + std::to_string(ErrorCount));

  // A NaN in the volume's matrix (VTK's picker segfaults on it).
  volume->SetScale(nan, 1.0, 1.0);
  ErrorCount = 0;
  for (int i = 0; i < 2; ++i)
  {
    picker->Pick(64, 64, 0.0, renderer);
    Check(picker->GetProp3D() == nullptr, "no pick on a prop with a NaN matrix");
  }
  Check(
    ErrorCount == 1, "one error for two picks on a NaN matrix, got " + std::to_string(ErrorCount));
  volume->SetScale(1.0, 1.0, 1.0);
  picker->Pick(64, 64, 0.0, renderer);
  Check(picker->GetProp3D() == volume, "a finite matrix picks again");
}
}

int TestPeelPickerBadInput(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  peeltest::ConfigureWindow(window, renderer, 128, 128);
  for (const char* defect :
    { "no scalars", "cell scalars", "too few values", "empty", "zero spacing" })
  {
    for (int mapperKind = 0; mapperKind < 3; ++mapperKind)
    {
      Case(defect, mapperKind, renderer, window);
    }
  }
  NonFiniteRay(renderer, window);
  renderer->RemoveAllViewProps();
  return peeltest::Result();
}
