// vtkPeelDeformFilter deforms every component of its input, each read at
// the same source. On a linear volume (trilinear interpolation is exact)
// whose components are f, 2f + 1 and 100 - f, with the fixed peel of
// TestPeelDeformFilter at 90 degrees:
//  - every output point keeps the components' relation (read at one
//    place), region by region, and empty points hold each component's own
//    minimum;
//  - region 3 follows the components as a volume property draws them:
//    independent components show where one with a weight above 0 has
//    opacity, dependent ones (LA) where their alpha does;
//  - independent components stay float; dependent ones keep the input's
//    type (unsigned char LA and RGBA);
//  - the input is not modified.
#include "PeelTestCheck.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace
{
using peeltest::Check;

double F(double x, double y, double z)
{
  return x + 2.0 * y + 3.0 * z;
}

// Component c of the input at a point where component 0 is f.
double Component(int c, double f)
{
  return c == 0 ? f : c == 1 ? 2.0 * f + 1.0 : 100.0 - f;
}

vtkNew<vtkImageData> Volume(int n, int components, int type)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->AllocateScalars(type, components);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    double p[3];
    image->GetPoint(id, p);
    // Unsigned char: f / 4, so that every value fits.
    const double f = type == VTK_UNSIGNED_CHAR ? F(p[0], p[1], p[2]) / 4.0 : F(p[0], p[1], p[2]);
    for (int c = 0; c < components; ++c)
    {
      values->SetComponent(id, c, Component(c, f));
    }
  }
  return image;
}

void PlaceFixed(vtkPeel* peel)
{
  vtkNew<vtkMatrix4x4> m;
  for (int i = 0; i < 3; ++i)
  {
    m->SetElement(i, i, 4.0);
    m->SetElement(i, 3, 10.0);
  }
  peel->SetTemplateMatrix(m);
  peel->SetOrientationModeToFixed();
  peel->SetAngle(90.0);
  const double any[3] = { 0.0, 0.0, 1.0 };
  peel->UpdateTemplateMatrix(any);
}

double At(vtkImageData* image, int i, int j, int k, int c)
{
  return image->GetScalarComponentAsDouble(i, j, k, c);
}
}

int TestPeelDeformFilterComponents(int, char*[])
{
  auto input = Volume(21, 3, VTK_FLOAT);
  const uint64_t before = peeltest::HashScalars(input);
  vtkNew<vtkPeel> peel;
  PlaceFixed(peel);
  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputData(input);
  deform->SetPeel(peel);
  deform->Update();
  vtkImageData* out = deform->GetOutput();
  vtkDataArray* values = out->GetPointData()->GetScalars();
  Check(values && values->GetNumberOfComponents() == 3 && values->GetDataType() == VTK_FLOAT,
    "three independent components: three float components");

  // Every point keeps the relation between its components, or is empty
  // (each component's minimum: f's is 0, 100 - f's is 100 - 120).
  int related = 0, empty = 0, broken = 0;
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    const double f = values->GetComponent(id, 0);
    const bool isEmpty = f == 0.0 && values->GetComponent(id, 1) == 1.0 &&
      values->GetComponent(id, 2) == 100.0 - F(20, 20, 20);
    bool ok = true;
    for (int c = 1; c < 3; ++c)
    {
      ok = ok && std::abs(values->GetComponent(id, c) - Component(c, f)) < 1e-3;
    }
    empty += isEmpty ? 1 : 0;
    related += ok && !isEmpty ? 1 : 0;
    broken += ok || isEmpty ? 0 : 1;
  }
  std::cout << related << " points keep the components' relation, " << empty << " are empty, "
            << broken << " neither\n";
  Check(broken == 0 && empty > 100 && related > 1000,
    "every component is read at the same source; empty points hold each one's minimum");
  // The region checks of TestPeelDeformFilter, for every component.
  for (int c = 0; c < 3; ++c)
  {
    const std::string what = "component " + std::to_string(c) + ": ";
    Check(std::abs(At(out, 8, 11, 12, c) - Component(c, F(12, 11, 12))) < 1e-3,
      what + "region 3 reads the flap");
    Check(std::abs(At(out, 12, 10, 8, c) - Component(c, F(12, 10, 8))) < 1e-3,
      what + "region 0 is untouched");
  }

  // Region 3 by the components' opacity: component 1 alone is seen, and
  // not at the flap's value there; then its weight 0 leaves component 0's
  // function (none: always seen).
  vtkNew<vtkPiecewiseFunction> hidden;
  hidden->AddPoint(-1000.0, 0.0);
  hidden->AddPoint(Component(1, F(12, 11, 12)) + 1.0, 0.0);
  hidden->AddPoint(Component(1, F(12, 11, 12)) + 2.0, 1.0);
  vtkNew<vtkPiecewiseFunction> never;
  never->AddPoint(-1000.0, 0.0);
  never->AddPoint(1000.0, 0.0);
  deform->SetScalarOpacity(0, never);
  deform->SetScalarOpacity(1, hidden);
  deform->SetScalarOpacity(2, never);
  deform->Update();
  Check(std::abs(At(deform->GetOutput(), 8, 11, 12, 1) - Component(1, F(8, 11, 12))) < 1e-3,
    "independent: where no component shows the flap, what lies below");
  deform->SetScalarOpacity(0, nullptr);
  deform->SetComponentWeight(0, 0.0);
  deform->Update();
  Check(std::abs(At(deform->GetOutput(), 8, 11, 12, 1) - Component(1, F(8, 11, 12))) < 1e-3,
    "independent: a component of weight 0 is not seen");
  deform->SetComponentWeight(0, 1.0);
  deform->Update();
  Check(std::abs(At(deform->GetOutput(), 8, 11, 12, 1) - Component(1, F(12, 11, 12))) < 1e-3,
    "independent: a component of weight 1 without a function shows the flap");
  Check(deform->GetComponentWeight(0) == 1.0 && deform->GetScalarOpacity(1) == hidden.Get(),
    "the component settings read back");
  Check(peeltest::HashScalars(input) == before, "the input is not modified");

  // Dependent luminance and alpha, unsigned char: the alpha decides region
  // 3 by the first function; the type is kept, the values rounded.
  auto la = Volume(21, 2, VTK_UNSIGNED_CHAR);
  vtkNew<vtkPeelDeformFilter> dependent;
  dependent->SetInputData(la);
  dependent->SetPeel(peel);
  dependent->IndependentComponentsOff();
  dependent->Update();
  vtkDataArray* laOut = dependent->GetOutput()->GetPointData()->GetScalars();
  Check(laOut && laOut->GetDataType() == VTK_UNSIGNED_CHAR && laOut->GetNumberOfComponents() == 2,
    "dependent components keep the input's type");
  // The flap's source is the grid point (12, 11, 12): its stored values.
  const double alphaThere = la->GetScalarComponentAsDouble(12, 11, 12, 1);
  Check(
    At(dependent->GetOutput(), 8, 11, 12, 1) == alphaThere, "dependent: region 3 reads the flap");
  vtkNew<vtkPiecewiseFunction> alpha;
  alpha->AddPoint(0.0, 0.0);
  alpha->AddPoint(alphaThere + 1.0, 0.0);
  alpha->AddPoint(alphaThere + 2.0, 1.0);
  dependent->SetScalarOpacity(alpha);
  dependent->Update();
  Check(At(dependent->GetOutput(), 8, 11, 12, 0) == la->GetScalarComponentAsDouble(8, 11, 12, 0),
    "dependent: where the alpha hides the flap, what lies below");
  auto rgba = Volume(12, 4, VTK_UNSIGNED_CHAR);
  dependent->SetInputData(rgba);
  dependent->Update();
  laOut = dependent->GetOutput()->GetPointData()->GetScalars();
  Check(laOut && laOut->GetDataType() == VTK_UNSIGNED_CHAR && laOut->GetNumberOfComponents() == 4,
    "RGBA keeps four unsigned char components");
  return peeltest::Result();
}
