// Jittering under the peel: the ray starts are jittered inside the peel's
// template-aware stretches as they are outside them, so the opening's floor
// and the flap lose their wood-grain rings as the rest of the volume does.
// Jittering must change about as large a share of the pixels inside the
// peel's footprint (where the open peel differs from the closed one) as
// outside it, and the image must match the baseline.
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

int TestPeelVolumeMapperJittering(int argc, char* argv[])
{
  peeltest::Scene scene(peeltest::MakePhantom(96), 300, 300);
  const double direction[3] = { 0.0, -0.5, 1.0 };
  peeltest::PlaceOnSurface(scene.Peel, scene.Phantom, direction, 0.5);
  vtkRenderWindow* window = scene.Window;
  peeltest::LookAt(scene.Renderer, scene.Phantom, 20.0, 25.0);
  scene.Peel->SetAngle(0.0);
  auto closed = peeltest::Grab(window);
  scene.Peel->SetAngle(120.0);
  auto open = peeltest::Grab(window);
  scene.Mapper->UseJitteringOn();
  auto jittered = peeltest::Grab(window);

  auto* c = vtkUnsignedCharArray::SafeDownCast(closed->GetPointData()->GetScalars());
  auto* o = vtkUnsignedCharArray::SafeDownCast(open->GetPointData()->GetScalars());
  auto* j = vtkUnsignedCharArray::SafeDownCast(jittered->GetPointData()->GetScalars());
  const unsigned char background[3] = { 26, 26, 38 };
  vtkIdType inside = 0, insideChanged = 0, outside = 0, outsideChanged = 0;
  for (vtkIdType i = 0; i < o->GetNumberOfTuples(); ++i)
  {
    bool peeled = false, changed = false, foreground = false;
    for (int k = 0; k < 3; ++k)
    {
      peeled = peeled || std::abs(int(o->GetValue(3 * i + k)) - c->GetValue(3 * i + k)) > 16;
      changed = changed || o->GetValue(3 * i + k) != j->GetValue(3 * i + k);
      foreground = foreground || o->GetValue(3 * i + k) != background[k];
    }
    if (!foreground)
    {
      continue;
    }
    (peeled ? inside : outside) += 1;
    (peeled ? insideChanged : outsideChanged) += changed;
  }
  const double insideShare = double(insideChanged) / std::max<vtkIdType>(inside, 1);
  const double outsideShare = double(outsideChanged) / std::max<vtkIdType>(outside, 1);
  std::cout << "jittering changes " << 100.0 * insideShare << "% of the peel's " << inside
            << " pixels and " << 100.0 * outsideShare << "% of the other " << outside << "\n";
  peeltest::Check(inside > 1000 && outsideShare > 0.1 && insideShare > 0.5 * outsideShare,
    "jittering acts inside the peel's footprint as outside it");
  peeltest::Check(peeltest::RegressionTest(window, argc, argv), "the image matches the baseline");
  return peeltest::Result();
}
