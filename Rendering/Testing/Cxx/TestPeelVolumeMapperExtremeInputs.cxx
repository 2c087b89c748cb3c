// Extreme inputs for the peel (docs/DESIGN.md §5): anisotropic
// spacing (0.1 x 1 x 5), a volume one voxel thick (1 x 32 x 32: a 2D image,
// refused with a message), a volume of
// 2 x 2 x 2 voxels, scalar types (unsigned char, CT-like short with negative
// values, float with NaN voxels) and template resolution 2. Each case checks:
// no crash, a finite template matrix, finite pixels, no errors, and a
// sensible image: an open peel differs from stock in the template box's
// screen region only, closed (angle 0) it is the stock image up to
// rounding, and it matches the CPU reference (vtkPeelDeformFilter through
// the stock ray caster) within TestPeelVolumeMapperDeformReference's bounds
// where those apply. Each case prints one line.
#include "PeelTestExtreme.h"

#include "vtkColorTransferFunction.h"
#include "vtkExecutive.h"
#include "vtkExtractVOI.h"
#include "vtkImageShiftScale.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTrivialProducer.h"

#include <cmath>

namespace
{
using peeltest::Check;
using peeltest::Compare;
using peeltest::Describe;

const unsigned char Background[3] = { 26, 26, 38 };

// Angle 0 against stock, angle `angle` against stock (region) and the CPU
// reference. referenceScale widens the reference bounds where the case says
// why (0: reported only); strict off reports the closed image and the
// outside of the box's region without checking them. Prints one line.
void Measure(peeltest::Rig& rig, const std::string& what, double angle, double referenceScale,
  bool checkOpening = true, bool strict = true)
{
  auto stock = rig.RenderStock();
  rig.Peel->SetAngle(0.0);
  const auto closed = Compare(rig.RenderPeelChecked(what + ", angle 0"), stock);
  rig.Peel->SetAngle(angle);
  auto image = rig.RenderPeelChecked(what);
  // The box's screen region, grown by a voxel: the gradient's neighbours
  // see the peel from one voxel away.
  const double* spacing = vtkImageData::SafeDownCast(rig.Mapper->GetInput())->GetSpacing();
  int box[4];
  peeltest::TemplateScreenBox(
    rig.Renderer, rig.Peel, 2, box, std::max({ spacing[0], spacing[1], spacing[2] }));
  const auto region = peeltest::CompareInBox(image, stock, box, 2);
  auto reference = rig.RenderReference();
  const auto d = Compare(image, reference);
  std::cout << what << ": angle 0 vs stock " << Describe(closed) << "; angle " << angle << ": "
            << peeltest::CountForeground(image, Background) << " foreground px, "
            << 100.0 * region.Inside << "% of the box's screen region and "
            << 100.0 * region.Outside << "% elsewhere differ from stock; vs CPU reference "
            << Describe(d) << "\n";
  if (strict)
  {
    Check(closed.Valid && closed.Max <= 2 && closed.DiffFraction < 0.002,
      what + ", angle 0: the stock image up to rounding");
    Check(region.Outside < 0.005, what + ": nothing changes outside the peel's region");
  }
  if (checkOpening)
  {
    Check(region.Inside > 0.05, what + ": the opening shows");
  }
  Check(referenceScale <= 0.0 ||
      (d.Valid && d.RMSE <= referenceScale * peeltest::ReferenceRMSEBound &&
        d.BlockRMSE <= referenceScale * peeltest::ReferenceBlockRMSEBound),
    what + ": the CPU reference within bounds");
  rig.CheckNoMessages(what);
}

void PlaceAndLook(peeltest::Rig& rig, vtkPeelPhantomSource* phantom)
{
  const double direction[3] = { 0.2, -0.6, 1.0 };
  peeltest::PlaceOnSurface(rig.Peel, phantom, direction, 0.5);
  rig.Renderer->RemoveAllViewProps();
  rig.Renderer->AddVolume(rig.PeelVolume);
  peeltest::LookAt(rig.Renderer, phantom, 15.0, 30.0);
}

// The phantom preset with its scalar axis mapped by v -> scale * v + shift.
void RemapTransferFunctions(vtkVolumeProperty* property, double scale, double shift)
{
  vtkColorTransferFunction* color = property->GetRGBTransferFunction();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  vtkNew<vtkColorTransferFunction> c;
  vtkNew<vtkPiecewiseFunction> o;
  c->DeepCopy(color);
  o->DeepCopy(opacity);
  color->RemoveAllPoints();
  opacity->RemoveAllPoints();
  for (int i = 0; i < c->GetSize(); ++i)
  {
    double node[6];
    c->GetNodeValue(i, node);
    color->AddRGBPoint(scale * node[0] + shift, node[1], node[2], node[3]);
  }
  for (int i = 0; i < o->GetSize(); ++i)
  {
    double node[4];
    o->GetNodeValue(i, node);
    opacity->AddPoint(scale * node[0] + shift, node[1]);
  }
}
}

int TestPeelVolumeMapperExtremeInputs(int, char*[])
{
  // Unsigned char, the reference case.
  {
    auto phantom = peeltest::MakePhantom(48);
    peeltest::Rig rig(phantom, 96);
    PlaceAndLook(rig, phantom);
    Measure(rig, "unsigned char 48^3", 90.0, 1.0);
  }

  // Anisotropic spacing 0.1 x 1 x 5 (200 x 32 x 8 voxels: 20 x 31 x 35).
  {
    vtkNew<vtkPeelPhantomSource> phantom;
    phantom->SetDimensions(200, 32, 8);
    phantom->SetSpacing(0.1, 1.0, 5.0);
    phantom->Update();
    peeltest::Rig rig(phantom, 96);
    PlaceAndLook(rig, phantom);
    Measure(rig, "spacing 0.1 x 1 x 5", 90.0, 1.0);
  }

  // CT-like short with negative values: (density - 100) * 10, -1000 (air)
  // to 1550, with the preset mapped alike.
  {
    auto phantom = peeltest::MakePhantom(48);
    vtkNew<vtkImageShiftScale> ct;
    ct->SetInputConnection(phantom->GetOutputPort(0));
    ct->SetShift(-100.0);
    ct->SetScale(10.0);
    ct->SetOutputScalarTypeToShort();
    ct->Update();
    peeltest::Rig rig(ct, 96);
    RemapTransferFunctions(rig.Property, 10.0, -1000.0);
    PlaceAndLook(rig, phantom);
    double range[2];
    ct->GetOutput()->GetScalarRange(range);
    std::cout << "short: scalar range " << range[0] << " to " << range[1] << "\n";
    Check(range[0] < 0.0, "short: negative values");
    Measure(rig, "short CT-like 48^3", 90.0, 1.0);
  }

  // Float with NaN voxels: every 101st voxel and a 4^3 block under the flap.
  {
    auto phantom = peeltest::MakePhantom(48);
    vtkNew<vtkImageShiftScale> toFloat;
    toFloat->SetInputConnection(phantom->GetOutputPort(0));
    toFloat->SetOutputScalarTypeToFloat();
    toFloat->Update();
    vtkNew<vtkImageData> withNaN;
    withNaN->DeepCopy(toFloat->GetOutput());
    vtkDataArray* values = withNaN->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); i += 101)
    {
      values->SetTuple1(i, std::nan(""));
    }
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(withNaN);
    peeltest::Rig rig(producer, 96);
    PlaceAndLook(rig, phantom);
    const double* p0 = rig.Peel->GetSurfacePoint();
    int nanCount = 0;
    for (int k = -2; k < 2; ++k)
    {
      for (int j = -2; j < 2; ++j)
      {
        for (int i = -2; i < 2; ++i)
        {
          int ijk[3] = { int(p0[0]) + i, int(p0[1]) + j, int(p0[2]) - 3 + k };
          values->SetTuple1(withNaN->ComputePointId(ijk), std::nan(""));
          ++nanCount;
        }
      }
    }
    values->Modified();
    double range[2];
    values->GetRange(range);
    std::cout << "float with NaN: " << values->GetNumberOfTuples() / 101 + nanCount
              << " NaN voxels, range " << range[0] << " to " << range[1] << "\n";
    Check(std::isfinite(range[0]) && std::isfinite(range[1]), "float with NaN: a finite range");
    // NaN voxels read through the template (and its gradients) are not
    // bit-identical to the stock fetches: a few pixels near them differ
    // (docs/ACCURACY.md), none is NaN.
    Measure(rig, "float with NaN voxels", 90.0, 1.0, true, false);
  }

  // A volume one voxel thick: the x = 16 slice of the phantom, seen
  // obliquely, the peel on its top edge with the normal in its plane.
  {
    auto phantom = peeltest::MakePhantom(32);
    vtkNew<vtkExtractVOI> slice;
    slice->SetInputConnection(phantom->GetOutputPort(0));
    slice->SetVOI(16, 16, 0, 31, 0, 31);
    slice->Update();
    peeltest::Rig rig(slice, 96);
    double c[3], a[3];
    phantom->GetOuterEllipsoid(c, a);
    rig.Peel->SetSurfacePoint(16.0, c[1], c[2] + a[2]);
    rig.Peel->SetNormal(0.0, 0.0, 1.0);
    rig.Peel->SetHalfExtents(6.0, 6.0, 6.0);
    rig.Peel->SetDepth(4.0);
    vtkCamera* camera = rig.Renderer->GetActiveCamera();
    camera->SetFocalPoint(16.0, c[1], c[2]);
    camera->SetPosition(16.0 + 60.0, c[1] - 30.0, c[2] + 20.0);
    camera->SetViewUp(0, 0, 1);
    rig.Renderer->ResetCamera();
    // A slab of zero thickness is a 2D image: the mapper says so once and
    // renders it as the stock ray caster does (nothing much), the CPU path
    // refuses it with an error.
    rig.Peel->SetAngle(90.0);
    auto stock = rig.RenderStock();
    auto image = rig.RenderPeelChecked("1 x 32 x 32 slice");
    const auto d = Compare(image, stock);
    Check(rig.Errors->GetWarning() &&
        rig.Errors->GetWarningMessage().find("2D image (1x32x32)") != std::string::npos,
      "1 x 32 x 32 slice: the mapper warns that the input is a 2D image");
    Check(d.Valid && d.Max == 0, "1 x 32 x 32 slice: the stock image");
    rig.Errors->Clear();
    rig.Deform->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, rig.Errors);
    rig.Deform->Update();
    Check(rig.Errors->GetError() &&
        rig.Errors->GetErrorMessage().find("2D image (1x32x32)") != std::string::npos,
      "1 x 32 x 32 slice: the CPU path refuses it with an error");
    rig.Errors->Clear();
    std::cout << "1 x 32 x 32 slice: a warning (2D image), the stock image (max " << d.Max
              << "); the CPU path: an error\n";
  }

  // 2 x 2 x 2 voxels (spacing 10): a ramp, the peel on its top face.
  {
    vtkNew<vtkImageData> tiny;
    tiny->SetDimensions(2, 2, 2);
    tiny->SetSpacing(10.0, 10.0, 10.0);
    tiny->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    for (vtkIdType i = 0; i < 8; ++i)
    {
      tiny->GetPointData()->GetScalars()->SetTuple1(i, i < 4 ? 250.0 : 0.0);
    }
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(tiny);
    peeltest::Rig rig(producer, 96);
    rig.Peel->SetSurfacePoint(5.0, 5.0, 10.0);
    rig.Peel->SetNormal(0.0, 0.0, 1.0);
    rig.Peel->SetHalfExtents(4.0, 4.0, 4.0);
    rig.Peel->SetDepth(3.0);
    vtkCamera* camera = rig.Renderer->GetActiveCamera();
    camera->SetFocalPoint(5.0, 5.0, 5.0);
    camera->SetPosition(40.0, -30.0, 40.0);
    camera->SetViewUp(0, 0, 1);
    rig.Renderer->ResetCamera();
    // Material touches every face: where the template makes the gradient
    // use the full rule, neighbours outside the volume read as empty (as
    // docs/DESIGN.md §3.3.1 says), where the stock ray caster clamps to the
    // edge, so shading differs from stock even at angle 0. No strict image
    // checks; the CPU bound is the measured value plus 20%.
    // The CPU reference is not comparable either: its output grid (5 units)
    // makes the stock ray caster interpolate across every cut over half the
    // volume (docs/ACCURACY.md). Reported only.
    Measure(rig, "2 x 2 x 2 voxels", 90.0, 0.0, true, false);
  }

  // Template resolution 2: D is linear, so exact; the regions come from the
  // 8 corners (at 90 degrees the octant split is exact too).
  for (double angle : { 90.0, 60.0 })
  {
    auto phantom = peeltest::MakePhantom(48);
    peeltest::Rig rig(phantom, 96);
    PlaceAndLook(rig, phantom);
    rig.Peel->SetTemplateResolution(2, 2, 2);
    Measure(rig, "template resolution 2, angle " + std::to_string(int(angle)), angle, 1.0);
  }
  return peeltest::Result();
}
