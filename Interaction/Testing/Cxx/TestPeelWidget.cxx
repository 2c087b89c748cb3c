// Interaction replays for vtkPeelWidget. Event
// streams are replayed through vtkInteractorEventRecorder:
//  1. a click on the phantom places the peel on the analytic outer surface
//     (within one voxel) with the analytic outward normal (within 5 degrees);
//  2. a drag on an edge of the box grows it along the axes of the direction
//     from the box centre to the grab point, a reverse drag shrinks it, and
//     the third axis is untouched; an image baseline of the scaled peel;
//  3. a click on the opening of that peel lands on the opening's floor (the
//     cut plane of the template), not on the peeled-away skin;
//  4. the keys step angle and depth, toggle the outline and start the
//     opening animation;
//  5. a long inward drag stops at the minimum half extent (no collapse).
//
// The phantom uses SmoothWidth 3: with the default 1.5 its voxel gradient
// itself (central differences of the trilinear interpolant) deviates from
// the analytic normal by more than any pick could undo (docs/ACCURACY.md,
// "Image-test bounds").
#include "PeelEventReplay.h"
#include "PeelRegressionTest.h"
#include "PeelTestCheck.h"
#include "PeelTestScene.h"
#include "PeelWidgetScene.h"

#include "vtkCommand.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorObserver.h"
#include "vtkInteractorStyleSwitch.h"
#include "vtkMatrix4x4.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelWidget.h"
#include "vtkRenderWindowInteractor.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
using peeltest::Check;

constexpr double Pi = 3.14159265358979323846;

// Data point of template point u under the peel's current matrix.
void TemplateToData(vtkPeel* peel, const double u[3], double p[3])
{
  const double in[4] = { u[0], u[1], u[2], 1.0 };
  double out[4];
  peel->GetTemplateMatrix()->MultiplyPoint(in, out);
  for (int i = 0; i < 3; ++i)
  {
    p[i] = out[i] / out[3];
  }
}

// Template point of data point p under the peel's current matrix.
void DataToTemplate(vtkPeel* peel, const double p[3], double u[3])
{
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(peel->GetTemplateMatrix(), inverse);
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  inverse->MultiplyPoint(in, out);
  for (int i = 0; i < 3; ++i)
  {
    u[i] = out[i] / out[3];
  }
}

// Display position of a data point (the volume has no user matrix).
void ToDisplay(vtkRenderer* renderer, const double p[3], double d[2])
{
  double display[3];
  vtkInteractorObserver::ComputeWorldToDisplay(renderer, p[0], p[1], p[2], display);
  d[0] = display[0];
  d[1] = display[1];
}

using peeltest::Drag;
using peeltest::Event;
using peeltest::Replay;

double AngleDegrees(const double a[3], const double b[3])
{
  const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  return std::acos(std::max(-1.0, std::min(1.0, dot / (la * lb)))) * 180.0 / Pi;
}
}

int TestPeelWidget(int argc, char* argv[])
{
  peeltest::WidgetScene w;
  peeltest::Scene& scene = w.View;
  const double* c = w.Center;
  const double* a = w.Axes;
  const double r = w.Radius;
  vtkRenderWindowInteractor* interactor = w.Interactor;
  vtkPeelWidget* widget = w.Widget;
  vtkPeelRepresentation* rep = w.Representation;
  scene.Peel->SetAngle(120.0);
  scene.Peel->SetHalfExtents(0.4 * r, 0.35 * r, 0.4 * r);
  scene.Peel->SetDepth(0.3 * r);
  // No peel until the first click places one.
  scene.Mapper->PeelEnabledOff();
  peeltest::EventCounter placed;
  int& placements = placed.Count;
  widget->AddObserver(vtkCommand::PlacePointEvent, placed.Command);
  w.Enable();

  // 1. A click at the window's centre, on the phantom.
  Replay(interactor,
    "# StreamVersion 1.1\n" + Event("LeftButtonPressEvent", 150, 150) +
      Event("LeftButtonReleaseEvent", 150, 150));
  Check(placements == 1, "the click placed the peel");
  {
    const double* p = scene.Peel->GetSurfacePoint();
    const double* n = scene.Peel->GetNormal();
    double q[3], gradient[3];
    double rr = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      q[i] = (p[i] - c[i]) / a[i];
      rr += q[i] * q[i];
    }
    rr = std::sqrt(rr);
    double gl = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      gradient[i] = q[i] / (a[i] * rr);
      gl += gradient[i] * gradient[i];
    }
    gl = std::sqrt(gl);
    // First-order distance to the ellipsoid |q| = 1 (voxels: spacing 1).
    const double distance = (rr - 1.0) / gl;
    const double angle = AngleDegrees(n, gradient);
    std::cout << "click on the phantom: distance to the analytic surface " << distance
              << " voxels, normal " << angle << " degrees from the analytic normal\n";
    Check(std::abs(distance) <= 1.0, "the peel lies within one voxel of the outer surface");
    Check(angle <= 5.0, "the normal lies within 5 degrees of the analytic normal");
  }

  scene.Mapper->PeelEnabledOn();

  // Drags the midpoint of the box's edge u = (1, t, 1) (the near top edge:
  // x points toward the viewer) by length pixels, outward (sign 1: away
  // from the box centre on screen) or inward (-1).
  auto dragEdge = [&](double sign, double length)
  {
    scene.Window->Render();
    const double edgeMid[3] = { 1.0, 0.0, 1.0 }, centreU[3] = { 0.0, 0.0, 0.0 };
    double edge[3], centre[3], de[2], dc[2];
    TemplateToData(scene.Peel, edgeMid, edge);
    TemplateToData(scene.Peel, centreU, centre);
    ToDisplay(scene.Renderer, edge, de);
    ToDisplay(scene.Renderer, centre, dc);
    double direction[2] = { de[0] - dc[0], de[1] - dc[1] };
    const double dl = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1]);
    direction[0] *= sign / dl;
    direction[1] *= sign / dl;
    Check(rep->ComputeInteractionState(static_cast<int>(std::lround(de[0])),
            static_cast<int>(std::lround(de[1]))) == vtkPeelRepresentation::OnBox,
      "the edge's midpoint is on the box");
    rep->ComputeInteractionState(-1000, -1000); // back to Outside
    Replay(interactor, Drag(de, direction, length, 6));
  };

  // 2. Drag scaling on that edge: the direction from the centre is
  // (1, 0, 1), so x and z scale and y does not.
  for (int pass = 0; pass < 2; ++pass)
  {
    const double sign = pass == 0 ? 1.0 : -1.0;
    double h0[3];
    scene.Peel->GetHalfExtents(h0);
    dragEdge(sign, 30.0);
    const double* h1 = scene.Peel->GetHalfExtents();
    std::cout << (pass == 0 ? "drag outward" : "drag inward") << ": half extents (" << h0[0] << ", "
              << h0[1] << ", " << h0[2] << ") -> (" << h1[0] << ", " << h1[1] << ", " << h1[2]
              << ")\n";
    Check(sign * (h1[0] - h0[0]) > 1.0 && sign * (h1[2] - h0[2]) > 1.0,
      pass == 0 ? "the outward drag grows x and z" : "the inward drag shrinks x and z");
    // The grab point is the edge point nearest the cursor, within a pixel
    // of the midpoint: its y component, and so y's share of the scaling,
    // is at most a few percent.
    Check(std::abs(h1[1] - h0[1]) <= 0.05 * std::abs(h1[0] - h0[0]), "the drag leaves y alone");
    Check(placements == 1, "a drag on the box does not place the peel");
  }

  // The peel after scaling, open at 120 degrees, with its outline.
  scene.Window->Render();
  const bool imagePassed = peeltest::RegressionTest(scene.Window, argc, argv);

  // 3. A click on the opening's floor centre, u = (0.5, 0, 0).
  scene.Window->Render();
  {
    const double floorCentre[3] = { 0.5, 0.0, 0.0 };
    double floor[3], d[2];
    TemplateToData(scene.Peel, floorCentre, floor);
    ToDisplay(scene.Renderer, floor, d);
    vtkNew<vtkMatrix4x4> before;
    before->DeepCopy(scene.Peel->GetTemplateMatrix());
    double oldNormal[3] = { before->GetElement(0, 2), before->GetElement(1, 2),
      before->GetElement(2, 2) };
    const double* h = scene.Peel->GetHalfExtents();
    const double hz = h[2];
    const int x = static_cast<int>(std::lround(d[0])), y = static_cast<int>(std::lround(d[1]));
    Replay(interactor,
      "# StreamVersion 1.1\n" + Event("LeftButtonPressEvent", x, y) +
        Event("LeftButtonReleaseEvent", x, y));
    Check(placements == 2, "the click on the opening placed the peel");
    double u[3];
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(before, inverse);
    const double* p = scene.Peel->GetSurfacePoint();
    const double in[4] = { p[0], p[1], p[2], 1.0 };
    double out[4];
    inverse->MultiplyPoint(in, out);
    for (int i = 0; i < 3; ++i)
    {
      u[i] = out[i] / out[3];
    }
    const double angle = AngleDegrees(scene.Peel->GetNormal(), oldNormal);
    std::cout << "click on the opening: hit at template (" << u[0] << ", " << u[1] << ", " << u[2]
              << "), " << u[2] * hz << " voxels from the cut plane; normal " << angle
              << " degrees from the cut plane's\n";
    Check(std::abs(u[2] * hz) <= 1.0, "the click on the opening lands on its floor");
    Check(u[0] > 0.0 && u[0] < 1.0 && std::abs(u[1]) < 1.0, "the hit lies inside the opening");
  }

  // 4. Keys: Up / Down step the angle, plus / minus the depth, "b" toggles
  // the outline, "a" starts the opening animation from 0.
  {
    const double angle0 = scene.Peel->GetAngle(), depth0 = scene.Peel->GetDepth();
    auto key = [&](int code, const char* sym)
    {
      std::ostringstream line;
      line << "# StreamVersion 1.1\nKeyPressEvent 150 150 0 " << code << " 0 " << sym << "\n";
      Replay(interactor, line.str());
    };
    key(0, "Up");
    Check(scene.Peel->GetAngle() == angle0 + widget->GetAngleStep(), "Up opens the peel further");
    key(0, "Down");
    key(0, "Down");
    Check(scene.Peel->GetAngle() == angle0 - widget->GetAngleStep(), "Down closes it");
    key('+', "plus");
    Check(scene.Peel->GetDepth() == depth0 + widget->GetDepthStep(), "plus cuts deeper");
    key('-', "minus");
    Check(std::abs(scene.Peel->GetDepth() - depth0) < 1e-12, "minus cuts less deep");
    key('b', "b");
    Check(!rep->GetOutlineVisibility(), "b hides the outline");
    key('b', "b");
    Check(rep->GetOutlineVisibility(), "b shows it again");
    const double target = scene.Peel->GetAngle();
    key('a', "a");
    Check(rep->GetAnimating() && scene.Peel->GetAngle() == 0.0, "a starts opening from 0");
    rep->AdvanceAnimation(1e300);
    Check(
      !rep->GetAnimating() && scene.Peel->GetAngle() == target, "the opening ends at the angle");

    // The style never sees the widget's characters: with VTK's default
    // vtkInteractorStyleSwitch, "a" would switch the camera to actor mode.
    vtkNew<vtkInteractorStyleSwitch> styleSwitch;
    interactor->SetInteractorStyle(styleSwitch);
    const std::string before = styleSwitch->GetCurrentStyle()->GetClassName();
    Replay(interactor,
      "# StreamVersion 1.1\nKeyPressEvent 150 150 0 97 0 a\nCharEvent 150 150 0 97 0 a\n");
    Check(before == styleSwitch->GetCurrentStyle()->GetClassName(),
      "the style keeps its mode when the widget takes \"a\"");
    rep->AdvanceAnimation(1e300);
    interactor->SetInteractorStyle(w.Style);
  }

  // 5. Scaling never inverts or collapses the box: a long inward drag stops
  // at the minimum half extent.
  dragEdge(-1.0, 400.0);
  {
    const double* h = scene.Peel->GetHalfExtents();
    std::cout << "long inward drag: half extents (" << h[0] << ", " << h[1] << ", " << h[2]
              << ")\n";
    Check(h[0] == rep->GetMinimumHalfExtent() && h[2] == rep->GetMinimumHalfExtent() && h[1] > 0.0,
      "a long inward drag stops at the minimum half extent");
  }

  widget->EnabledOff();
  return (peeltest::Result() == EXIT_SUCCESS && imagePassed) ? EXIT_SUCCESS : EXIT_FAILURE;
}
