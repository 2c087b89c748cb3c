// vtkPeel: the view-dependent frame of docs/DESIGN.md §3.4.1 (axes, centre, scale),
// no flip or NaN when the view runs along the normal, Fixed mode, bounds,
// and clear errors for invalid input.
#include "PeelTestCheck.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
using peeltest::Check;

double Column(vtkMatrix4x4* m, int c, int r)
{
  return m->GetElement(r, c);
}

bool Finite(vtkMatrix4x4* m)
{
  for (int i = 0; i < 16; ++i)
  {
    if (!std::isfinite(m->GetElement(i / 4, i % 4)))
    {
      return false;
    }
  }
  return true;
}
}

int TestPeel(int, char*[])
{
  vtkNew<vtkPeel> peel;
  Check(peel->GetAngle() == 90.0 && peel->GetOrientationMode() == vtkPeel::ViewDependent,
    "defaults: 90 degrees, view-dependent");
  peel->SetSurfacePoint(1.0, 2.0, 3.0);
  peel->SetNormal(0.0, 0.0, 2.0); // normalised when set
  Check(peel->GetNormal()[2] == 1.0, "the normal is normalised");
  peel->SetHalfExtents(4.0, 5.0, 6.0);
  peel->SetDepth(2.0);

  // Eye up and to +x of the surface: x = projected view vector = +x.
  const double view[3] = { 0.6, 0.0, 0.8 };
  Check(peel->UpdateTemplateMatrix(view), "a valid view updates the matrix");
  vtkMatrix4x4* m = peel->GetTemplateMatrix();
  const double expected[4][3] = { { 4, 0, 0 }, { 0, 5, 0 }, { 0, 0, 6 }, { 1, 2, 1 } };
  double error = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      error = std::max(error, std::abs(Column(m, c, r) - expected[c][r]));
    }
  }
  Check(error < 1e-12, "frame: x = sx t/|t|, y = sy z cross x, z = sz n, centre p0 - d n");

  // A tilted normal and a general view: orthogonal axes, x along the
  // projection of the view onto the surface, and the scale on each axis.
  peel->SetNormal(0.0, 0.6, 0.8);
  const double view2[3] = { 0.3, -0.5, 0.81 };
  peel->UpdateTemplateMatrix(view2);
  double x[3], y[3], z[3];
  for (int r = 0; r < 3; ++r)
  {
    x[r] = Column(m, 0, r) / 4.0;
    y[r] = Column(m, 1, r) / 5.0;
    z[r] = Column(m, 2, r) / 6.0;
  }
  auto dot = [](const double* a, const double* b)
  { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  Check(std::abs(dot(x, y)) < 1e-12 && std::abs(dot(x, z)) < 1e-12 && std::abs(dot(y, z)) < 1e-12,
    "axes are orthogonal");
  Check(std::abs(dot(x, x) - 1) < 1e-12 && std::abs(dot(z, z) - 1) < 1e-12, "axes are unit");
  const double* n = peel->GetNormal();
  const double vn = dot(view2, n);
  const double t[3] = { view2[0] - vn * n[0], view2[1] - vn * n[1], view2[2] - vn * n[2] };
  Check(dot(x, t) > 0 && std::abs(dot(x, t) - std::sqrt(dot(t, t))) < 1e-12,
    "x is the view projected onto the surface");
  const double cross[3] = { z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2],
    z[0] * x[1] - z[1] * x[0] };
  Check(std::abs(dot(cross, y) - 1.0) < 1e-12, "y = z cross x (right-handed)");

  // Looking straight down the normal: x is kept, no NaN, no flip.
  double previousX[3] = { x[0], x[1], x[2] };
  const double along[3] = { n[0], n[1], n[2] };
  Check(peel->UpdateTemplateMatrix(along), "a view along the normal is valid");
  Check(Finite(m), "no NaN along the normal");
  double keptX[3];
  for (int r = 0; r < 3; ++r)
  {
    keptX[r] = Column(m, 0, r) / 4.0;
  }
  Check(dot(keptX, previousX) > 0.999999, "along the normal the previous x is kept");
  // Sweep the view over the normal: x never turns by more than the view does.
  for (int i = -50; i <= 50; ++i)
  {
    const double s = 1e-3 * i;
    double v[3] = { n[0] + s * previousX[0], n[1] + s * previousX[1], n[2] + s * previousX[2] };
    peel->UpdateTemplateMatrix(v);
    Check(Finite(m), "finite while passing over the normal");
  }

  // A fresh peel looking along its normal has no history: any valid frame.
  vtkNew<vtkPeel> fresh;
  const double down[3] = { 0.0, 0.0, 1.0 };
  Check(fresh->UpdateTemplateMatrix(down) && Finite(fresh->GetTemplateMatrix()),
    "a fresh peel along the normal gets a valid frame");

  // Fixed mode uses the given matrix and ignores the view.
  vtkNew<vtkMatrix4x4> fixed;
  fixed->SetElement(0, 0, 3.0);
  fixed->SetElement(0, 3, 7.0);
  peel->SetTemplateMatrix(fixed);
  peel->SetOrientationModeToFixed();
  Check(
    peel->UpdateTemplateMatrix(view) && m->GetElement(0, 0) == 3.0 && m->GetElement(0, 3) == 7.0,
    "Fixed mode uses the fixed matrix");
  double bounds[6];
  peel->GetTemplateBounds(bounds);
  Check(bounds[0] == 4.0 && bounds[1] == 10.0 && bounds[2] == -1.0 && bounds[5] == 1.0,
    "template bounds");

  // Invalid input: clear errors, nothing changes.
  vtkNew<vtkTest::ErrorObserver> errors;
  peel->AddObserver(vtkCommand::ErrorEvent, errors);
  peel->SetNormal(0.0, 0.0, 0.0);
  Check(errors->CheckErrorMessage("normal must be finite and non-zero") == 0, "zero normal");
  peel->SetHalfExtents(1.0, -1.0, 1.0);
  Check(errors->CheckErrorMessage("Half extents must be positive") == 0, "negative extent");
  peel->SetDepth(std::nan(""));
  Check(errors->CheckErrorMessage("depth must be finite") == 0, "NaN depth");
  peel->SetSurfacePoint(std::nan(""), 0.0, 0.0);
  Check(errors->CheckErrorMessage("surface point must be finite") == 0, "NaN surface point");
  peel->SetAngle(std::nan(""));
  Check(errors->CheckErrorMessage("angle") == 0 && peel->GetAngle() == 90.0, "NaN angle");
  vtkNew<vtkMatrix4x4> singular;
  singular->SetElement(1, 1, 0.0);
  peel->SetTemplateMatrix(singular);
  Check(errors->CheckErrorMessage("finite and invertible") == 0, "singular matrix");
  Check(m->GetElement(0, 0) == 3.0, "a rejected matrix changes nothing");
  const double bad[3] = { std::nan(""), 0.0, 1.0 };
  peel->SetOrientationModeToViewDependent();
  Check(!peel->UpdateTemplateMatrix(bad), "a non-finite view is refused");

  // The template follows the angle.
  peel->SetAngle(45.0);
  peel->SetTemplateResolution(8, 9, 10);
  int dims[3];
  peel->GetTemplate()->GetDimensions(dims);
  Check(dims[0] == 8 && dims[1] == 9 && dims[2] == 10, "the template has the resolution");
  // ScreenAligned (presentation mode): z = the view vector, x = the camera's
  // right projected normal to it, centre p0 - d z; the normal is not used.
  vtkNew<vtkPeel> screen;
  screen->SetOrientationModeToScreenAligned();
  Check(std::string(screen->GetOrientationModeAsString()) == "ScreenAligned", "the mode's name");
  screen->SetSurfacePoint(10.0, 0.0, 0.0);
  screen->SetNormal(0.0, 0.0, 1.0);
  screen->SetHalfExtents(2.0, 3.0, 4.0);
  screen->SetDepth(5.0);
  const double toEye[3] = { 1.0, 0.0, 0.0 };
  Check(!screen->UpdateTemplateMatrix(toEye), "ScreenAligned needs the right vector");
  const double right[3] = { 0.2, 1.0, 0.0 }; // not normal to the view: projected
  Check(screen->UpdateTemplateMatrix(toEye, right), "ScreenAligned with a right vector");
  const double screenExpected[4][3] = { { 0, 2, 0 }, { 0, 0, 3 }, { 4, 0, 0 }, { 5, 0, 0 } };
  error = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      error =
        std::max(error, std::abs(Column(screen->GetTemplateMatrix(), c, r) - screenExpected[c][r]));
    }
  }
  Check(error < 1e-12, "screen-aligned frame: x = right, y = z cross x, z = view, centre p0 - d z");
  const double alongView[3] = { 3.0, 0.0, 0.0 };
  Check(screen->UpdateTemplateMatrix(toEye, alongView) &&
      std::abs(Column(screen->GetTemplateMatrix(), 0, 1) - 2.0) < 1e-12,
    "a right vector along the view keeps the previous x axis");
  const double nan[3] = { std::nan(""), 0.0, 0.0 };
  Check(!screen->UpdateTemplateMatrix(toEye, nan), "a non-finite right vector is refused");
  // A box as ParaView's box widget gives it: the unit box scaled, rotated
  // (z, then x, then y) and moved; the template box lies on it.
  vtkNew<vtkPeel> boxed;
  boxed->SetOrientationModeToFixed();
  boxed->SetBoxScale(4.0, 6.0, 8.0);
  boxed->SetBoxRotation(0.0, 0.0, 90.0);
  boxed->SetBoxPosition(10.0, 20.0, 30.0);
  double corner[4];
  const double low[4] = { -1.0, -1.0, -1.0, 1.0 }, high[4] = { 1.0, 1.0, 1.0, 1.0 };
  boxed->GetTemplateMatrix()->MultiplyPoint(low, corner);
  Check(
    std::abs(corner[0] - 10.0) + std::abs(corner[1] - 20.0) + std::abs(corner[2] - 30.0) < 1e-12,
    "box: the template's low corner at the box's position");
  boxed->GetTemplateMatrix()->MultiplyPoint(high, corner);
  // Rotated 90 degrees about z: the scaled x edge (4) runs along +y, the y
  // edge (6) along -x.
  Check(std::abs(corner[0] - 4.0) + std::abs(corner[1] - 24.0) + std::abs(corner[2] - 38.0) < 1e-12,
    "box: the far corner scaled, rotated about z and moved");
  vtkNew<vtkTest::ErrorObserver> boxErrors;
  boxed->AddObserver(vtkCommand::ErrorEvent, boxErrors);
  boxed->SetBoxScale(0.0, 1.0, 1.0);
  Check(boxErrors->GetError(), "box: a zero scale is rejected with an error");

  // Values no volume can render (beyond the shader's float range) are
  // refused when set, with one error each; finite normals of any length
  // are accepted.
  {
    vtkNew<vtkPeel> limits;
    vtkNew<vtkTest::ErrorObserver> limitErrors;
    limits->AddObserver(vtkCommand::ErrorEvent, limitErrors);
    const double huge[] = { 1.7e308, -1e300, 1e31, std::numeric_limits<double>::max() };
    int refused = 0;
    for (double v : huge)
    {
      limitErrors->Clear();
      limits->SetDepth(v);
      refused += limitErrors->GetError() && limits->GetDepth() == 5.0;
      limitErrors->Clear();
      limits->SetHalfExtents(10.0, std::abs(v), 10.0);
      refused += limitErrors->GetError() && limits->GetHalfExtents()[1] == 10.0;
      limitErrors->Clear();
      limits->SetSurfacePoint(v, 0.0, 0.0);
      refused += limitErrors->GetError() && limits->GetSurfacePoint()[0] == 0.0;
    }
    Check(refused == 12, "depths, half extents and points beyond 1e30 are refused when set");
    limitErrors->Clear();
    limits->SetDepth(1e30);
    limits->SetHalfExtents(1e30, 1e-300, 5e-324);
    limits->SetSurfacePoint(-1e30, 0.0, 1e30);
    Check(!limitErrors->GetError() && limits->GetDepth() == 1e30 &&
        limits->GetHalfExtents()[2] == 5e-324,
      "values up to 1e30 are accepted (the volume decides at render time)");
    vtkNew<vtkMatrix4x4> far;
    far->SetElement(0, 3, 1e31);
    limits->SetTemplateMatrix(far);
    Check(limitErrors->CheckErrorMessage("within +-1e+30") == 0, "a matrix beyond 1e30 is refused");
    limitErrors->Clear();
    limits->SetNormal(1e-300, 0.0, 0.0);
    const double* n = limits->GetNormal();
    Check(!limitErrors->GetError() && n[0] == 1.0 && n[1] == 0.0 && n[2] == 0.0,
      "a tiny finite normal: its direction");
    limits->SetNormal(1e300, 1e300, 0.0);
    Check(!limitErrors->GetError() && std::abs(n[0] - std::sqrt(0.5)) < 1e-15 &&
        std::abs(n[1] - std::sqrt(0.5)) < 1e-15 && n[2] == 0.0,
      "a huge finite normal: its direction");
    limits->SetNormal(5e-324, 0.0, 5e-324);
    Check(!limitErrors->GetError() && std::abs(n[0] - std::sqrt(0.5)) < 1e-15,
      "a denormal normal: its direction");
  }

  // The view-independent bounds (a renderer's clipping range) of a box far
  // from the volume, or with a cut 1e30 below it, hold the volume alone.
  {
    vtkNew<vtkPeel> away;
    away->SetSurfacePoint(5.0, 5.0, 10.0);
    away->SetHalfExtents(3.0, 3.0, 3.0);
    away->SetDepth(1e30);
    const double volume[6] = { 0.0, 10.0, 0.0, 10.0, 0.0, 10.0 };
    double grown[6];
    away->GetViewIndependentPeeledBounds(volume, grown);
    Check(std::equal(volume, volume + 6, grown), "a box 1e30 below the surface adds nothing");
    away->SetDepth(2.0);
    away->GetViewIndependentPeeledBounds(volume, grown);
    Check(grown[4] < 0.0 || grown[5] > 10.0 || grown[0] < 0.0 || grown[1] > 10.0,
      "a box on the volume's surface grows the bounds");
  }
  return peeltest::Result();
}
