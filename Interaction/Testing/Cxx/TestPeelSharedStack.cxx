// One vtkPeelStack shared by a vtkPeelVolumeMapper, a vtkPeelDeformFilter
// and a vtkPeelRepresentation (SetPeels on each), on the widget tests'
// phantom:
//  - a click of the representation (MultiplePeels) adds its peel to the
//    stack, which the mapper draws and the filter applies: the change of
//    membership modifies the mapper, and the next frame rebuilds the shader
//    once;
//  - moving, scaling, turning and animating the shared peel changes the
//    filter's time and never the mapper's: no rebuild;
//  - a second peel added and the selected one removed each rebuild once;
//  - a representation without a stack of its own edits the stack of its
//    volume's vtkPeelVolumeMapper;
//  - a mapper given another stack no longer follows the first.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"
#include "PeelWidgetScene.h"

#include "vtkPeelDeformFilter.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelStack.h"

namespace
{
using peeltest::Check;
}

int TestPeelSharedStack(int, char*[])
{
  peeltest::WidgetScene w;
  peeltest::Scene& scene = w.View;
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  vtkPeelRepresentation* rep = w.Representation;
  vtkNew<vtkPeelStack> shared;
  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputConnection(w.Phantom->GetOutputPort(0));
  mapper->SetPeels(shared);
  deform->SetPeels(shared);
  rep->SetPeels(shared);
  rep->MultiplePeelsOn();
  Check(mapper->GetPeels() == shared && deform->GetPeels() == shared && rep->GetPeels() == shared &&
      mapper->GetNumberOfPeels() == 0,
    "one stack for the mapper, the filter and the representation");
  scene.Peel->SetAngle(100.0);
  scene.Peel->SetHalfExtents(0.3 * w.Radius, 0.25 * w.Radius, 0.3 * w.Radius);
  scene.Peel->SetDepth(0.3 * w.Radius);
  w.Enable();
  const vtkIdType builds = mapper->GetNumberOfShaderBuilds();
  Check(builds == 1, "the first frame builds the (stock) shader");

  vtkMTimeType mapperTime = mapper->GetMTime();
  Check(rep->Click(150, 150) == vtkPeelRepresentation::Added && shared->GetNumberOfPeels() == 1 &&
      mapper->GetPeel() == scene.Peel && deform->GetPeel() == scene.Peel,
    "a click adds the representation's peel to the shared stack");
  Check(mapper->GetMTime() > mapperTime, "the change of membership modifies the mapper");
  scene.Window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == builds + 1, "adding a peel rebuilds once");

  deform->Update();
  vtkMTimeType deformTime = deform->GetMTime();
  mapperTime = mapper->GetMTime();
  rep->StartAnimation(0.0);
  for (int f = 1; f <= 6; ++f)
  {
    rep->AdvanceAnimation(0.2 * f);
    rep->StepDepth(0.5);
    const double* h = scene.Peel->GetHalfExtents();
    scene.Peel->SetHalfExtents(h[0] + 0.2, h[1], h[2] + 0.1);
    const double* p = scene.Peel->GetSurfacePoint();
    scene.Peel->SetSurfacePoint(p[0] + 0.1, p[1], p[2]);
    scene.Renderer->GetActiveCamera()->Azimuth(5.0);
    scene.Window->Render();
  }
  Check(mapper->GetNumberOfShaderBuilds() == builds + 1 && mapper->GetMTime() == mapperTime,
    "moving, scaling and animating the shared peel never rebuilds the shader");
  Check(deform->GetMTime() > deformTime, "the filter follows the shared peel");

  Check(rep->Click(150, 150, true) == vtkPeelRepresentation::Added &&
      shared->GetNumberOfPeels() == 2 && deform->GetNumberOfPeels() == 2 &&
      rep->GetPeel() == shared->GetPeel(1),
    "a Shift+click adds a second peel to the shared stack, selected");
  scene.Window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == builds + 2, "a second peel rebuilds once");

  // A representation edits only the stack it is given (it knows nothing of
  // the mapper): without one it sees no boxes, with the mapper's it does.
  vtkNew<vtkPeelRepresentation> plain;
  plain->SetVolume(scene.Volume);
  plain->SetRenderer(scene.Renderer);
  plain->MultiplePeelsOn();
  Check(plain->GetPeels() == nullptr && plain->PickPeelBox(150, 150) < 0,
    "without a stack, no peels to edit");
  plain->SetPeels(mapper->GetPeels());
  Check(plain->PickPeelBox(150, 150) >= 0, "given the mapper's stack, its peels' boxes");

  Check(rep->RemoveSelectedPeel() && shared->GetNumberOfPeels() == 1 &&
      mapper->GetPeel() == scene.Peel && rep->GetPeel() == scene.Peel,
    "removing the selected peel removes it from the shared stack");
  scene.Window->Render();
  Check(mapper->GetNumberOfShaderBuilds() == builds + 3, "removing a peel rebuilds once");

  vtkNew<vtkPeelStack> other;
  mapper->SetPeels(other);
  mapperTime = mapper->GetMTime();
  shared->RemoveAllPeels();
  Check(mapper->GetMTime() == mapperTime && deform->GetNumberOfPeels() == 0,
    "a mapper given another stack no longer follows the first");
  mapper->SetPeels(nullptr);
  Check(
    mapper->GetPeels() != nullptr && mapper->GetPeels() != other, "SetPeels(nullptr): a new stack");
  return peeltest::Result();
}
