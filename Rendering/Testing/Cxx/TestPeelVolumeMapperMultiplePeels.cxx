// Several peels at once (vtkPeelVolumeMapper::AddPeel; docs/DESIGN.md §3.5):
//  - the baseline (up close): two overlapping explore peels on the phantom,
//    the second (B) placed on the floor of the first's (A) opening and added
//    after it, so that it opens that floor in turn: the later peel samples
//    through the earlier one;
//  - the GPU image against vtkPeelDeformFilter with the same two peels,
//    rendered by the stock mapper (the CPU reference; bounds as in
//    TestPeelVolumeMapperDeformReference: the largest measured values plus
//    20%), in both orders, also where B (or the order) changes the image;
//    negative controls: the CPU with A alone, the CPU in the other order;
//  - four peels (two more, apart) against the CPU's four; negative control:
//    the CPU without the two;
//  - the shader is built for the number of peels: adding or removing peels
//    rebuilds it once, animating them never; with all peels removed the
//    image is the stock mapper's exactly;
//  - AddPeel refuses a peel twice, a null peel and a ninth peel.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkMatrix4x4.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelStack.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkTestErrorObserver.h"

#include <vector>

namespace
{
using peeltest::Check;
using peeltest::PlaceOnFloor;
}

int TestPeelVolumeMapperMultiplePeels(int argc, char* argv[])
{
  peeltest::Scene scene(peeltest::MakePhantom(80), 256, 256);
  vtkPeelPhantomSource* phantom = scene.Phantom;
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  vtkPeel* a = scene.Peel;
  const double direction[3] = { 0.2, -0.6, 1.0 };
  peeltest::PlaceOnSurface(a, phantom, direction, 0.5);
  a->SetAngle(110.0);
  vtkVolume* volume = scene.Volume;
  vtkRenderer* renderer = scene.Renderer;
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(renderer, phantom, 15.0, 30.0);
  window->Render(); // orients A for this view
  vtkNew<vtkPeel> b;
  PlaceOnFloor(b, a);
  b->SetAngle(120.0);
  Check(mapper->AddPeel(b) && mapper->GetNumberOfPeels() == 2 && mapper->GetPeel(1) == b,
    "a second peel");

  // The CPU reference on a twice finer grid.
  peeltest::CpuReference reference(scene);
  vtkPeelDeformFilter* deform = reference.Deform;
  vtkVolume* stockVolume = reference.Volume;
  auto render = [&](vtkVolume* v) { return peeltest::GrabAlone(renderer, window, v); };
  // The GPU render orients the view-dependent peels; the CPU then uses
  // their matrices. Returns both images.
  auto both = [&](const std::vector<vtkPeel*>& gpuPeels, const std::vector<vtkPeel*>& cpuPeels)
  {
    mapper->RemoveAllPeels();
    for (vtkPeel* peel : gpuPeels)
    {
      mapper->AddPeel(peel);
    }
    auto gpu = render(volume);
    deform->RemoveAllPeels();
    for (vtkPeel* peel : cpuPeels)
    {
      deform->AddPeel(peel);
    }
    auto cpu = render(stockVolume);
    return std::make_pair(gpu, cpu);
  };
  auto report = [](const peeltest::Difference& d, const char* what)
  {
    std::cout << what << ": GPU vs CPU RMSE " << d.RMSE << ", max " << d.Max << ", block RMSE "
              << d.BlockRMSE << ", differing pixels " << 100.0 * d.DiffFraction << "%\n";
  };
  // The RMSE of a against b over the pixels where b and c differ by more
  // than 32 levels in some channel (where a peel changes the image).
  auto maskedRMSE = [](vtkImageData* a, vtkImageData* b, vtkImageData* c, vtkIdType& count)
  {
    auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
    auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
    auto* pc = vtkUnsignedCharArray::SafeDownCast(c->GetPointData()->GetScalars());
    double sum = 0.0;
    count = 0;
    for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
    {
      int change = 0;
      for (int k = 0; k < 3; ++k)
      {
        change = std::max(change, std::abs(int(pb->GetValue(3 * i + k)) - pc->GetValue(3 * i + k)));
      }
      if (change > 32)
      {
        ++count;
        for (int k = 0; k < 3; ++k)
        {
          const double delta = int(pa->GetValue(3 * i + k)) - pb->GetValue(3 * i + k);
          sum += delta * delta;
        }
      }
    }
    return count > 0 ? std::sqrt(sum / (3.0 * count)) : 0.0;
  };
  const double RMSEBound = 10.7;
  const double BlockRMSEBound = 5.4;
  // Where B changes the image the differences are mostly B's cut surfaces
  // (the CPU's grid ramps across them). Bounds: the values measured on
  // llvmpipe plus 20%; each negative control exceeds its bound
  // (docs/SEVERAL_PEELS.md, "Tests").
  const double MaskedRMSEBound = 35.3;
  const double OrderRMSEBound = 43.4;
  const double FourRMSEBound = 13.2;
  const double FourBlockRMSEBound = 7.2;
  const auto ab = both({ a, b }, { a, b });
  const auto abDiff = peeltest::Compare(ab.first, ab.second);
  report(abDiff, "A then B");
  Check(abDiff.Valid && abDiff.RMSE <= RMSEBound && abDiff.BlockRMSE <= BlockRMSEBound,
    "A then B: the GPU matches the CPU reference");
  const auto ba = both({ b, a }, { b, a });
  const auto baDiff = peeltest::Compare(ba.first, ba.second);
  report(baDiff, "B then A");
  Check(baDiff.Valid && baDiff.RMSE <= RMSEBound && baDiff.BlockRMSE <= BlockRMSEBound,
    "B then A: the GPU matches the CPU reference");
  // Where B changes the GPU's image (A alone against A then B), the CPU
  // with B must show the change, and the CPU without it must not.
  const auto aOnly = both({ a }, { a });
  vtkIdType changed = 0;
  const double withB = maskedRMSE(ab.second, ab.first, aOnly.first, changed);
  const double withoutB = maskedRMSE(aOnly.second, ab.first, aOnly.first, changed);
  std::cout << "where B changes the GPU image (" << changed << " pixels): the CPU with B RMSE "
            << withB << ", without B " << withoutB << "\n";
  Check(changed > 400, "B changes the image");
  Check(withB <= MaskedRMSEBound && withoutB > MaskedRMSEBound,
    "the CPU reference shows B's opening where the GPU does");
  // The order: A then B and B then A differ where the boxes overlap, on the
  // GPU as on the CPU.
  vtkIdType reordered = 0;
  const double orderCPU = maskedRMSE(ba.second, ba.first, ab.first, reordered);
  const double orderWrong = maskedRMSE(ab.second, ba.first, ab.first, reordered);
  std::cout << "the order changes " << reordered << " pixels of the GPU image; there the CPU in "
            << "the same order RMSE " << orderCPU << ", in the other " << orderWrong << "\n";
  Check(reordered > 100 && orderCPU <= OrderRMSEBound && orderWrong > OrderRMSEBound,
    "the order matters where the boxes overlap, as on the CPU");

  // Four peels: two more, apart from the first two.
  vtkNew<vtkPeel> c, d;
  const double left[3] = { -1.0, -0.3, 0.4 };
  const double right[3] = { 1.0, -0.5, 0.2 };
  peeltest::PlaceOnSurface(c, phantom, left, 0.4);
  peeltest::PlaceOnSurface(d, phantom, right, 0.4);
  for (vtkPeel* p : { c.Get(), d.Get() })
  {
    const double* h = p->GetHalfExtents();
    p->SetHalfExtents(0.6 * h[0], 0.6 * h[1], 0.6 * h[2]);
    p->SetAngle(100.0);
  }
  const auto fourImages = both({ a, b, c, d }, { a, b, c, d });
  const auto four = peeltest::Compare(fourImages.first, fourImages.second);
  report(four, "four peels");
  Check(four.Valid && four.RMSE <= FourRMSEBound && four.BlockRMSE <= FourBlockRMSEBound,
    "four peels: the GPU matches the CPU reference");
  deform->RemovePeel(c);
  deform->RemovePeel(d);
  const auto two = peeltest::Compare(fourImages.first, render(stockVolume));
  report(two, "control, CPU without C and D");
  Check(two.BlockRMSE > FourBlockRMSEBound, "the comparison sees C and D");

  // Shader builds: one per change of the number of peels, none when they
  // move.
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  mapper->SetPeel(a);
  mapper->AddPeel(b);
  window->Render();
  vtkIdType builds = mapper->GetNumberOfShaderBuilds();
  for (int frame = 0; frame < 4; ++frame)
  {
    a->SetAngle(80.0 + 10.0 * frame);
    b->SetAngle(150.0 - 10.0 * frame);
    b->SetDepth(b->GetDepth() * 1.05);
    renderer->GetActiveCamera()->Azimuth(3.0);
    window->Render();
  }
  Check(mapper->GetNumberOfShaderBuilds() == builds, "animating two peels never rebuilds");
  mapper->AddPeel(c);
  mapper->AddPeel(d);
  window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == builds + 1, "two more peels: one build");
  mapper->RemovePeel(c);
  mapper->RemovePeel(d);
  window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == builds + 2, "back to two: one build");

  // Refusals.
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->GetPeels()->AddObserver(vtkCommand::ErrorEvent, errors);
  Check(!mapper->AddPeel(a) && errors->CheckErrorMessage("already applied") == 0 &&
      mapper->GetNumberOfPeels() == 2,
    "the same peel twice is refused");
  Check(!mapper->AddPeel(nullptr) && errors->CheckErrorMessage("null") == 0, "null is refused");
  std::vector<vtkSmartPointer<vtkPeel>> extra;
  for (int i = 0; i < 7; ++i)
  {
    extra.push_back(vtkSmartPointer<vtkPeel>::New());
    mapper->AddPeel(extra.back());
  }
  Check(mapper->GetNumberOfPeels() == vtkPeelStack::GetMaximumNumberOfPeels() &&
      errors->CheckErrorMessage("the most") == 0,
    "a ninth peel is refused");

  // No peels: the stock image exactly.
  mapper->RemoveAllPeels();
  auto none = render(volume);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> plainMapper;
  peeltest::ConfigureMapper(plainMapper, phantom);
  auto plainVolume = peeltest::MakeVolume(plainMapper);
  auto stock = render(plainVolume);
  const auto bare = peeltest::Compare(none, stock);
  std::cout << "all peels removed vs the stock mapper: max difference " << bare.Max << "\n";
  Check(bare.Valid && bare.Max == 0, "all peels removed: the stock image");

  // The baseline: A then B, as first placed.
  mapper->SetPeel(a);
  mapper->AddPeel(b);
  a->SetAngle(110.0);
  b->SetAngle(120.0);
  peeltest::LookAt(renderer, phantom, 15.0, 30.0);
  render(volume);
  PlaceOnFloor(b, a);
  // Up close, so that B's opening in A's floor fills the view.
  renderer->GetActiveCamera()->SetFocalPoint(b->GetSurfacePoint());
  renderer->GetActiveCamera()->Zoom(2.0);
  renderer->ResetCameraClippingRange();
  window->Render();
  const bool passed = peeltest::RegressionTest(window, argc, argv);
  return (peeltest::Result() == EXIT_SUCCESS && passed) ? EXIT_SUCCESS : EXIT_FAILURE;
}
