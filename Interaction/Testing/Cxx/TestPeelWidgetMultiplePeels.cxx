// Several peels with vtkPeelWidget (vtkPeelRepresentation::MultiplePeels),
// replayed through vtkInteractorEventRecorder on the phantom:
//  1. with no peel drawn, a click adds the representation's peel;
//  2. a click on the surface outside its box adds a second peel there (on
//     the outer surface), selected;
//  3. a click inside the first peel's box selects it, moving nothing;
//  4. a Shift+click there adds a third peel on the floor of the first's
//     opening (the cut plane of its template);
//  5. Delete removes the selected peel from the mapper and selects the one
//     added last of those left; BackSpace removes the rest; a click adds a
//     peel again;
//  6. an image baseline of three peels with their outlines (the selected
//     one blue, the others grey).
#include "PeelEventReplay.h"
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"
#include "PeelWidgetScene.h"

#include "vtkCommand.h"
#include "vtkInteractorObserver.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelStack.h"
#include "vtkPeelWidget.h"
#include "vtkRenderWindowInteractor.h"

#include <cmath>

namespace
{
using peeltest::Check;
using peeltest::ClickStream;
using peeltest::KeyStream;
using peeltest::Replay;

// Where the ray through a display point first meets the outer ellipsoid,
// normalised (1 on its surface).
double EllipsoidRadius(vtkPeel* peel, const double c[3], const double a[3])
{
  const double* p = peel->GetSurfacePoint();
  double r = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    r += (p[i] - c[i]) * (p[i] - c[i]) / (a[i] * a[i]);
  }
  return std::sqrt(r);
}

// The display position of template point u of a peel.
void TemplateToDisplay(vtkRenderer* renderer, vtkPeel* peel, const double u[3], int d[2])
{
  const double in[4] = { u[0], u[1], u[2], 1.0 };
  double p[4], display[3];
  peel->GetTemplateMatrix()->MultiplyPoint(in, p);
  vtkInteractorObserver::ComputeWorldToDisplay(renderer, p[0], p[1], p[2], display);
  d[0] = static_cast<int>(std::lround(display[0]));
  d[1] = static_cast<int>(std::lround(display[1]));
}
}

int TestPeelWidgetMultiplePeels(int argc, char* argv[])
{
  peeltest::WidgetScene w;
  peeltest::Scene& scene = w.View;
  const double* c = w.Center;
  const double* a = w.Axes;
  const double r = w.Radius;
  vtkRenderWindowInteractor* interactor = w.Interactor;
  vtkPeelWidget* widget = w.Widget;
  vtkPeelRepresentation* rep = w.Representation;
  vtkPeelVolumeMapper* mapper = scene.Mapper;
  scene.Peel->SetAngle(120.0);
  scene.Peel->SetHalfExtents(0.3 * r, 0.25 * r, 0.3 * r);
  scene.Peel->SetDepth(0.3 * r);
  mapper->RemoveAllPeels();
  rep->SetPeels(mapper->GetPeels());
  rep->MultiplePeelsOn();
  peeltest::EventCounter placed, selected;
  int& placements = placed.Count;
  int& selections = selected.Count;
  widget->AddObserver(vtkCommand::PlacePointEvent, placed.Command);
  widget->AddObserver(vtkCommand::InteractionEvent, selected.Command);
  w.Enable();

  // 1. No peel is drawn: a click adds the representation's own.
  Replay(interactor, ClickStream(150, 150));
  Check(mapper->GetNumberOfPeels() == 1 && mapper->GetPeel(0) == scene.Peel &&
      rep->GetPeel() == scene.Peel && placements == 1,
    "1: the first click adds the representation's peel");
  Check(std::abs(EllipsoidRadius(scene.Peel, c, a) - 1.0) < 0.03, "1: on the outer surface");
  scene.Window->Render();

  // 2. Outside its box, on the surface: a second peel, selected.
  Replay(interactor, ClickStream(95, 110));
  vtkPeel* second = mapper->GetPeel(1);
  Check(mapper->GetNumberOfPeels() == 2 && second && rep->GetPeel() == second && placements == 2,
    "2: a click outside the box adds a peel, selected");
  Check(second && std::abs(EllipsoidRadius(second, c, a) - 1.0) < 0.03,
    "2: the new peel on the outer surface");
  Check(second && second->GetHalfExtents()[0] == scene.Peel->GetHalfExtents()[0] &&
      second->GetAngle() == scene.Peel->GetAngle(),
    "2: the new peel takes the selected one's size and angle");
  scene.Window->Render();

  // 3. Inside the first peel's box (its projected template centre, in the
  // opening): selects it and moves nothing.
  const double inside[3] = { 0.5, 0.0, 0.3 };
  int d[2];
  TemplateToDisplay(scene.Renderer, scene.Peel, inside, d);
  double before[3];
  std::copy(scene.Peel->GetSurfacePoint(), scene.Peel->GetSurfacePoint() + 3, before);
  Check(rep->PickPeelBox(d[0], d[1]) == 0, "3: the click is on the first peel's box");
  Replay(interactor, ClickStream(d[0], d[1]));
  Check(rep->GetPeel() == scene.Peel && mapper->GetNumberOfPeels() == 2 && selections >= 1 &&
      scene.Peel->GetSurfacePoint()[0] == before[0] &&
      scene.Peel->GetSurfacePoint()[2] == before[2],
    "3: a click on another peel's box selects it");
  scene.Window->Render();

  // 4. Shift+click there: a third peel, on the floor of the first's
  // opening.
  TemplateToDisplay(scene.Renderer, scene.Peel, inside, d);
  Replay(interactor, ClickStream(d[0], d[1], 1));
  vtkPeel* third = mapper->GetPeel(2);
  Check(mapper->GetNumberOfPeels() == 3 && third && rep->GetPeel() == third,
    "4: Shift+click adds a peel inside a box");
  if (third)
  {
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(scene.Peel->GetTemplateMatrix(), inverse);
    const double* p = third->GetSurfacePoint();
    const double in[4] = { p[0], p[1], p[2], 1.0 };
    double u[4];
    inverse->MultiplyPoint(in, u);
    std::cout << "third peel's surface point in the first's template space: (" << u[0] << ", "
              << u[1] << ", " << u[2] << ")\n";
    Check(std::abs(u[2]) < 0.1 && u[0] > 0.0 && u[0] < 1.0,
      "4: the third peel sits on the first's cut floor");
  }
  // 6. (before removing) The three peels and their outlines.
  scene.Window->Render();
  const bool passed = peeltest::RegressionTest(scene.Window, argc, argv);

  // 5. Delete removes the selected (third); the last added of the rest
  // (the second) is selected.
  Replay(interactor, KeyStream("Delete", 0));
  Check(mapper->GetNumberOfPeels() == 2 && mapper->GetPeels()->IndexOf(third) < 0 &&
      rep->GetPeel() == second,
    "5: Delete removes the selected peel");
  Replay(interactor, KeyStream("BackSpace", 8));
  Replay(interactor, KeyStream("BackSpace", 8));
  Check(mapper->GetNumberOfPeels() == 0, "5: BackSpace removes the rest");
  Replay(interactor, ClickStream(150, 150));
  Check(mapper->GetNumberOfPeels() == 1, "5: a click adds a peel again");
  return (peeltest::Result() == EXIT_SUCCESS && passed) ? EXIT_SUCCESS : EXIT_FAILURE;
}
