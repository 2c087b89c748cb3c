// Bad input to the peel mapper and the CPU path: a 2D image, an
// empty image, an image without scalars, zero and negative spacing. Each
// gives a message that names the problem, renders without crashing and
// without a non-finite pixel, and leaves the input as it was. A peeled
// render and a deformation of good input leave it as it was too (the
// scalars are hashed byte for byte before and after). A damaged template
// (wrong components, no array) gives both an error and the mapper draws the
// stock image.
#include "PeelTestExtreme.h"

#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkTrivialProducer.h"

#include <string>

namespace
{
using peeltest::Check;

/// A float volume of the given dimensions and spacing filled with a ramp.
vtkSmartPointer<vtkImageData> MakeImage(int nx, int ny, int nz, double sx, double sy, double sz)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(sx, sy, sz);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    values->SetValue(i, static_cast<float>(i % 97));
  }
  return image;
}

/// Renders the peel mapper, the stock mapper and the CPU path on one input;
/// checks that the mapper's and the filter's messages name the problem
/// (none expected where both are empty), that the pixels are finite and
/// that the input is unchanged.
void Case(const std::string& what, vtkImageData* image, const std::string& mapperMessage,
  const std::string& filterMessage, bool renderStock = true)
{
  const uint64_t before = peeltest::HashScalars(image);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(image);
  peeltest::Rig rig(producer, 64);
  // The stock mapper and the filter's executive report these inputs too.
  rig.StockMapper->AddObserver(vtkCommand::ErrorEvent, rig.Errors);
  rig.Deform->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, rig.Errors);
  rig.Peel->SetSurfacePoint(8.0, 8.0, 16.0);
  rig.Peel->SetNormal(0.0, 0.0, 1.0);
  rig.Peel->SetHalfExtents(6.0, 5.0, 6.0);
  rig.Peel->SetDepth(4.0);
  rig.Peel->SetAngle(100.0);
  vtkCamera* camera = rig.Renderer->GetActiveCamera();
  camera->SetFocalPoint(8.0, 8.0, 8.0);
  camera->SetPosition(8.0, -40.0, 40.0);
  rig.Renderer->ResetCamera();
  rig.RenderPeel();
  Check(peeltest::FinitePixels(rig.Window), what + ": finite pixels (peel mapper)");
  const std::string mapper = rig.Errors->GetErrorMessage() + rig.Errors->GetWarningMessage();
  rig.Errors->Clear();
  if (renderStock)
  {
    rig.RenderStock();
  }
  rig.Errors->Clear();
  rig.Deform->Update();
  const std::string filter = rig.Errors->GetErrorMessage();
  rig.Errors->Clear();
  auto lastLine = [](const std::string& m)
  {
    const size_t end = m.find_last_not_of("\n");
    const size_t start = end == std::string::npos ? 0 : m.rfind('\n', end);
    return m.empty() ? std::string("none") : m.substr(start == std::string::npos ? 0 : start + 1);
  };
  std::cout << what << ": mapper: " << lastLine(mapper) << "; filter: " << lastLine(filter) << "\n";
  Check(mapperMessage.empty() ? mapper.empty() : mapper.find(mapperMessage) != std::string::npos,
    what + ": the mapper's message names the problem (" + mapperMessage + ")");
  Check(filterMessage.empty() ? filter.empty() : filter.find(filterMessage) != std::string::npos,
    what + ": the filter's message names the problem (" + filterMessage + ")");
  Check(peeltest::HashScalars(image) == before, what + ": the input is unchanged");
}
}

int TestPeelVolumeMapperBadInput(int, char*[])
{
  // Good input: peeled and deformed, the input keeps every byte.
  Case("good input, 17^3", MakeImage(17, 17, 17, 1.0, 1.0, 1.0), "", "");

  Case("a 2D image (17x17x1)", MakeImage(17, 17, 1, 1.0, 1.0, 1.0), "2D image (17x17x1)",
    "2D image (17x17x1)");
  // The mapper draws nothing for a zero spacing (a frame that can hang).
  Case("zero spacing", MakeImage(17, 17, 17, 0.0, 1.0, 1.0), "spacing is (0, 1, 1)",
    "spacing must be positive");
  Case("negative spacing", MakeImage(17, 17, 17, -1.0, 1.0, 1.0), "spacing must be positive",
    "spacing must be positive");

  // Fewer values than points: no read beyond the array (the stock mapper
  // would read past its end, so only the peel mapper and the filter see it).
  auto shortScalars = MakeImage(17, 17, 17, 1.0, 1.0, 1.0);
  shortScalars->GetPointData()->GetScalars()->SetNumberOfTuples(17 * 17 * 16);
  Case("fewer values than points", shortScalars, "4624 values for 4913 points",
    "4624 tuples for 4913 points", false);

  vtkNew<vtkImageData> empty;
  Case("an empty image", empty, "no point or cell scalars", "no point scalars");
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(8, 8, 8);
  Case("an image without scalars", noScalars, "no point or cell scalars", "no point scalars");

  // A damaged template (its array replaced by three components, then
  // removed): the mapper draws the stock image, and both say what is wrong.
  for (int damage = 0; damage < 2; ++damage)
  {
    auto image = MakeImage(17, 17, 17, 1.0, 1.0, 1.0);
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(image);
    peeltest::Rig rig(producer, 64);
    rig.Deform->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, rig.Errors);
    rig.Peel->SetSurfacePoint(8.0, 8.0, 16.0);
    rig.Peel->SetHalfExtents(6.0, 5.0, 6.0);
    rig.Peel->SetDepth(4.0);
    rig.Peel->SetAngle(100.0);
    rig.Renderer->ResetCamera();
    auto stock = rig.Render(1);
    vtkImageData* peelTemplate = rig.Peel->GetTemplate();
    if (damage == 0)
    {
      vtkNew<vtkFloatArray> three;
      three->SetNumberOfComponents(3);
      three->SetNumberOfTuples(peelTemplate->GetNumberOfPoints());
      three->Fill(0.0);
      peelTemplate->GetPointData()->SetScalars(three);
    }
    else
    {
      peelTemplate->GetPointData()->SetScalars(nullptr);
    }
    peelTemplate->Modified();
    const auto peeled = rig.Render(0);
    Check(peeltest::FinitePixels(rig.Window), "a damaged template: finite pixels");
    rig.Render(0);
    const std::string mapper = rig.Errors->GetErrorMessage();
    Check(mapper.find("4-component") == mapper.rfind("4-component"),
      "a damaged template: the error is given once, not every frame");
    rig.Errors->Clear();
    rig.Deform->Update();
    const std::string filter = rig.Errors->GetErrorMessage();
    const char* what = damage == 0 ? "a 3-component template" : "a template without its array";
    std::cout << what << ": mapper: " << mapper.substr(mapper.rfind("): ") + 3)
              << "filter: " << filter.substr(filter.rfind("): ") + 3);
    Check(mapper.find("4-component float scalars") != std::string::npos,
      std::string(what) + ": the mapper's error names the problem");
    Check(filter.find("no 4-component float array") != std::string::npos,
      std::string(what) + ": the filter's error names the problem");
    Check(peeltest::Compare(peeled, stock).Max == 0, std::string(what) + ": the stock image");
  }
  return peeltest::Result();
}
