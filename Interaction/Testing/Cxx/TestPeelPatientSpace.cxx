// An image with a direction matrix and an origin (patient space) renders,
// picks and peels as exactly the same world object as the axis-aligned
// image placed by a vtkVolume UserMatrix holding that direction and origin:
// turned, mirrored and oblique directions, and a volume whose own
// UserMatrix mirrors. For each: the images before and after a click at one
// pixel (RMSE <= 2, 8-bit units), the click placed in both with the same
// world point and normal, a vtkPeelPicker pick on the peeled volume at the
// same world point, a feature-aligned peel and vtkPeelFeaturePlacement's
// placement the same in world space, and vtkPeelDeformFilter's output
// keeping the direction with the axis-aligned image's values. With
// PEEL_EXTREME_DUMP set to a folder, the peeled images are written there.
#include "PeelTestCheck.h"
#include "PeelTestScene.h"

#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkPeelFeaturePlacement.h"
#include "vtkPeelPicker.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelStack.h"

#include <array>
#include <cmath>
#include <string>

namespace
{
using peeltest::Check;
using Matrix3 = std::array<double, 9>;

Matrix3 Rotation(double x, double y, double z, double radians)
{
  const double n = std::sqrt(x * x + y * y + z * z);
  x /= n;
  y /= n;
  z /= n;
  const double c = std::cos(radians), s = std::sin(radians), t = 1.0 - c;
  return { t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c,
    t * y * z - s * x, t * x * z - s * y, t * y * z + s * x, t * z * z + c };
}

Matrix3 Times(const Matrix3& a, const Matrix3& b)
{
  Matrix3 m{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      for (int k = 0; k < 3; ++k)
      {
        m[3 * r + c] += a[3 * r + k] * b[3 * k + c];
      }
    }
  }
  return m;
}

/// [direction | origin] as a 4x4.
void Place(const Matrix3& direction, const double origin[3], vtkMatrix4x4* m)
{
  m->Identity();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m->SetElement(r, c, direction[3 * r + c]);
    }
    m->SetElement(r, 3, origin[r]);
  }
}

/// One side of a comparison: an image, its peel mapper, volume, renderer,
/// window, representation and picker.
struct Side
{
  vtkNew<vtkImageData> Image;
  vtkNew<vtkImageData> Labels;
  vtkNew<vtkPeel> Peel;
  vtkNew<vtkPeelVolumeMapper> Mapper;
  vtkSmartPointer<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkPeelRepresentation> Representation;

  Side(vtkPeelPhantomSource* phantom, const Matrix3& direction, const double origin[3],
    vtkMatrix4x4* userMatrix)
  {
    this->Image->ShallowCopy(phantom->GetDensityOutput());
    this->Labels->ShallowCopy(phantom->GetLabelOutput());
    for (vtkImageData* image : { this->Image.Get(), this->Labels.Get() })
    {
      image->SetOrigin(origin[0], origin[1], origin[2]);
      image->SetDirectionMatrix(direction.data());
    }
    this->Mapper->SetInputData(this->Image);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(0.5);
    this->Mapper->SetPeel(this->Peel);
    this->Peel->SetAngle(120.0);
    this->Volume = peeltest::MakeVolume(this->Mapper);
    if (userMatrix)
    {
      this->Volume->SetUserMatrix(userMatrix);
    }
    this->Renderer->AddVolume(this->Volume);
    peeltest::ConfigureWindow(this->Window, this->Renderer, 200, 200);
    this->Representation->SetPeel(this->Peel);
    this->Representation->SetVolume(this->Volume);
    this->Representation->SetRenderer(this->Renderer);
  }

  void WorldPeel(double point[3], double normal[3])
  {
    vtkMatrix4x4* m = this->Volume->GetMatrix();
    const double* p = this->Peel->GetSurfacePoint();
    const double* n = this->Peel->GetNormal();
    const double p4[4] = { p[0], p[1], p[2], 1.0 };
    double w[4];
    m->MultiplyPoint(p4, w);
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(m, inverse);
    double length = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      point[r] = w[r];
      normal[r] = inverse->GetElement(0, r) * n[0] + inverse->GetElement(1, r) * n[1] +
        inverse->GetElement(2, r) * n[2];
      length += normal[r] * normal[r];
    }
    for (int r = 0; r < 3; ++r)
    {
      normal[r] /= std::sqrt(length);
    }
  }
};

double Distance(const double a[3], const double b[3])
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The world pick of a vtkPeelPicker at a pixel; false for a miss.
bool PickWorld(Side& side, int x, int y, double world[3])
{
  vtkNew<vtkPeelPicker> picker;
  if (!picker->Pick(x, y, 0.0, side.Renderer))
  {
    return false;
  }
  picker->GetPickPosition(world);
  return true;
}

void CompareSides(const std::string& name, const Matrix3& direction, vtkMatrix4x4* userMatrix,
  vtkPeelPhantomSource* phantom)
{
  const double origin[3] = { 10.0, -20.0, 5.0 };
  const double zero[3] = { 0.0, 0.0, 0.0 };
  const Matrix3 identity = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  // B: the axis-aligned image at the phantom's own origin (0), placed by
  // userMatrix * [direction | origin].
  vtkNew<vtkMatrix4x4> placement, combined;
  Place(direction, origin, placement);
  if (userMatrix)
  {
    vtkMatrix4x4::Multiply4x4(userMatrix, placement, combined);
  }
  else
  {
    combined->DeepCopy(placement);
  }
  Side turned(phantom, direction, origin, userMatrix);
  Side aligned(phantom, identity, zero, combined);

  // The same camera for both: the world centre, seen from (30, 25) degrees.
  double c[3], a[3];
  phantom->GetOuterEllipsoid(c, a);
  const double centre[4] = { c[0], c[1], c[2], 1.0 };
  double worldCentre[4];
  combined->MultiplyPoint(centre, worldCentre);
  for (Side* side : { &turned, &aligned })
  {
    side->Mapper->PeelEnabledOff();
    peeltest::Orbit(side->Renderer, worldCentre, 30.0, 25.0, 1.25);
  }
  aligned.Renderer->GetActiveCamera()->DeepCopy(turned.Renderer->GetActiveCamera());
  aligned.Renderer->ResetCameraClippingRange();

  // Before the click, and the stock mapper drawing the axis-aligned image.
  auto before = peeltest::Grab(turned.Window);
  auto beforeAligned = peeltest::Grab(aligned.Window);
  const peeltest::Difference plain = peeltest::Compare(before, beforeAligned);
  std::cout << name << ": unpeeled RMSE " << plain.RMSE << " (max " << plain.Max << ")\n";
  Check(plain.Valid && plain.RMSE <= 2.0, name + ": the unpeeled images agree (RMSE <= 2)");
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  stock->SetInputData(aligned.Image);
  stock->SetAutoAdjustSampleDistances(0);
  stock->SetSampleDistance(0.5);
  auto stockVolume = peeltest::MakeVolume(stock);
  stockVolume->SetUserMatrix(combined);
  auto stockImage = peeltest::GrabAlone(aligned.Renderer, aligned.Window, stockVolume);
  const peeltest::Difference againstStock = peeltest::Compare(before, stockImage);
  std::cout << name << ": against the stock mapper's UserMatrix image RMSE " << againstStock.RMSE
            << "\n";
  Check(againstStock.Valid && againstStock.RMSE <= 2.0,
    name + ": the unpeeled image is the stock mapper's for the UserMatrix placement");
  peeltest::GrabAlone(aligned.Renderer, aligned.Window, aligned.Volume);

  // A click at the same pixel places both peels at the same world point.
  const int x = 110, y = 112;
  const bool placedTurned = turned.Representation->PlaceAtDisplayPosition(x, y);
  const bool placedAligned = aligned.Representation->PlaceAtDisplayPosition(x, y);
  Check(placedTurned && placedAligned, name + ": the click is placed on both");
  double pt[3], nt[3], pa[3], na[3];
  turned.WorldPeel(pt, nt);
  aligned.WorldPeel(pa, na);
  std::cout << name << ": click points " << Distance(pt, pa) << " apart, normals cos "
            << Dot(nt, na) << "\n";
  Check(Distance(pt, pa) < 1e-6 && Dot(nt, na) > 1.0 - 1e-9,
    name + ": the clicks' world points and normals agree");
  for (Side* side : { &turned, &aligned })
  {
    side->Peel->SetHalfExtents(9.0, 8.0, 9.0);
    side->Peel->SetDepth(5.0);
    side->Mapper->PeelEnabledOn();
  }
  auto after = peeltest::Grab(turned.Window);
  auto afterAligned = peeltest::Grab(aligned.Window);
  const peeltest::Difference peeled = peeltest::Compare(after, afterAligned);
  const peeltest::Difference opened = peeltest::Compare(after, before);
  std::cout << name << ": peeled RMSE " << peeled.RMSE << " (max " << peeled.Max
            << "), the peel changes " << 100.0 * opened.DiffFraction << "% of the pixels\n";
  Check(peeled.Valid && peeled.RMSE <= 2.0, name + ": the peeled images agree (RMSE <= 2)");
  peeltest::Dump(after, "PatientSpace " + name + " clicked");
  peeltest::Dump(afterAligned, "PatientSpace " + name + " clicked, UserMatrix");
  Check(opened.DiffFraction > 0.02, name + ": the peel opens the volume");

  // The analytic mode, and a second peel on the floor of the first, agree.
  for (Side* side : { &turned, &aligned })
  {
    side->Mapper->SetSamplingModeToAnalytic();
  }
  auto analyticImage = peeltest::Grab(turned.Window);
  const peeltest::Difference analytic =
    peeltest::Compare(analyticImage, peeltest::Grab(aligned.Window));
  std::cout << name << ": the analytic mode changes "
            << 100.0 * peeltest::Compare(analyticImage, after).DiffFraction << "% of the pixels\n";
  vtkNew<vtkPeel> secondTurned, secondAligned;
  vtkPeel* seconds[2] = { secondTurned, secondAligned };
  int k = 0;
  for (Side* side : { &turned, &aligned })
  {
    side->Mapper->SetSamplingModeToTemplate();
    peeltest::PlaceOnFloor(seconds[k], side->Peel);
    seconds[k]->SetAngle(120.0);
    side->Mapper->AddPeel(seconds[k++]);
  }
  const peeltest::Difference two =
    peeltest::Compare(peeltest::Grab(turned.Window), peeltest::Grab(aligned.Window));
  std::cout << name << ": analytic RMSE " << analytic.RMSE << ", two peels RMSE " << two.RMSE
            << "\n";
  Check(analytic.Valid && analytic.RMSE <= 2.0, name + ": the analytic images agree");
  Check(two.Valid && two.RMSE <= 2.0, name + ": the two-peel images agree");
  for (int i = 0; i < 2; ++i)
  {
    (i ? aligned : turned).Mapper->RemovePeel(seconds[i]);
  }

  // A pick on the peeled volume lands on the same world point.
  double wt[3], wa[3];
  const bool hitTurned = PickWorld(turned, x, y, wt);
  const bool hitAligned = PickWorld(aligned, x, y, wa);
  Check(hitTurned && hitAligned && Distance(wt, wa) < 1e-6,
    name + ": picks in the opening agree in world space");

  // vtkPeelFeaturePlacement's peel over the feature, and the peel aligned
  // with the feature, agree too.
  double ft[3], fn[3], fa[3], fna[3];
  bool featurePlaced = true;
  for (Side* side : { &turned, &aligned })
  {
    vtkNew<vtkPeelFeaturePlacement> place;
    place->SetFeatureMask(side->Labels);
    place->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    place->SetSurfaceImage(side->Image);
    place->SetSurfaceValue(20.0);
    place->SetPeel(side->Peel);
    place->SetRenderer(side->Renderer);
    place->SetProp(side->Volume);
    featurePlaced = place->Update() && featurePlaced;
  }
  turned.WorldPeel(ft, fn);
  aligned.WorldPeel(fa, fna);
  std::cout << name << ": feature placements " << Distance(ft, fa) << " apart\n";
  Check(featurePlaced && Distance(ft, fa) < 1e-6 && Dot(fn, fna) > 1.0 - 1e-9,
    name + ": the feature placements agree in world space");
  auto overFeature = peeltest::Grab(turned.Window);
  for (Side* side : { &turned, &aligned })
  {
    side->Mapper->SetFeatureMask(side->Labels);
    side->Mapper->SetFeatureLabel(vtkPeelPhantomSource::Feature);
    side->Mapper->SetAlignmentToFeature();
  }
  auto featureImage = peeltest::Grab(turned.Window);
  const peeltest::Difference feature =
    peeltest::Compare(featureImage, peeltest::Grab(aligned.Window));
  const peeltest::Difference realigned = peeltest::Compare(featureImage, overFeature);
  std::cout << name << ": feature-aligned RMSE " << feature.RMSE << ", the alignment changes "
            << 100.0 * realigned.DiffFraction << "% of the pixels\n";
  Check(feature.Valid && feature.RMSE <= 2.0, name + ": the feature-aligned images agree");
  peeltest::Dump(featureImage, "PatientSpace " + name + " feature");
  Check(realigned.DiffFraction > 0.001, name + ": the feature alignment changes the peel");

  // The CPU path keeps the direction, with the axis-aligned image's values.
  vtkNew<vtkPeelDeformFilter> deformTurned, deformAligned;
  deformTurned->SetInputData(turned.Image);
  deformTurned->SetPeel(turned.Peel);
  deformAligned->SetInputData(aligned.Image);
  deformAligned->SetPeel(aligned.Peel);
  deformTurned->Update();
  deformAligned->Update();
  vtkImageData* outTurned = deformTurned->GetOutput();
  vtkImageData* outAligned = deformAligned->GetOutput();
  auto* vt = vtkFloatArray::SafeDownCast(outTurned->GetPointData()->GetScalars());
  auto* va = vtkFloatArray::SafeDownCast(outAligned->GetPointData()->GetScalars());
  double largest = vt && va && vt->GetNumberOfValues() == va->GetNumberOfValues() ? 0.0 : 1e30;
  for (vtkIdType i = 0; largest < 1e30 && i < vt->GetNumberOfValues(); ++i)
  {
    largest = std::max(largest, std::abs(double(vt->GetValue(i)) - va->GetValue(i)));
  }
  bool sameDirection = true;
  for (int i = 0; i < 9; ++i)
  {
    sameDirection = sameDirection &&
      outTurned->GetDirectionMatrix()->GetData()[i] ==
        turned.Image->GetDirectionMatrix()->GetData()[i];
  }
  std::cout << name << ": deformed values differ by " << largest << "\n";
  Check(sameDirection, name + ": the deformed output keeps the input's direction");
  Check(largest < 1e-3, name + ": the deformed values are the axis-aligned image's");
}
}

int TestPeelPatientSpace(int, char*[])
{
  auto phantom = vtkSmartPointer<vtkPeelPhantomSource>::New();
  phantom->SetDimensions(48, 48, 48);
  phantom->SetSpacing(1.0, 1.2, 0.9);
  phantom->Update();
  const Matrix3 flipX = { -1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const Matrix3 flipY = { 1, 0, 0, 0, -1, 0, 0, 0, 1 };
  const Matrix3 oblique = Rotation(1.0, 2.0, 3.0, 0.7);
  CompareSides("turned 90 degrees", Rotation(0.0, 0.0, 1.0, 0.5 * M_PI), nullptr, phantom);
  CompareSides("oblique", oblique, nullptr, phantom);
  CompareSides("mirrored", flipX, nullptr, phantom);
  CompareSides("mirrored oblique", Times(oblique, flipY), nullptr, phantom);
  // A volume whose own UserMatrix mirrors (determinant -1), over a turned
  // direction.
  vtkNew<vtkMatrix4x4> mirror;
  mirror->SetElement(2, 2, -1.0);
  mirror->SetElement(0, 3, 4.0);
  CompareSides(
    "turned, under a mirroring UserMatrix", Rotation(0.0, 1.0, 0.0, 0.4), mirror, phantom);
  return peeltest::Result();
}
