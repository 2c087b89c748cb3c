// Extreme peel parameters and views (docs/DESIGN.md §5): peel
// angles 0 to 180 and out of range, half extents from 1e-6 to 1e6 of the
// volume, unusable frames, singular and non-finite fixed matrices, the view
// exactly along the normal, the camera inside the template box and a
// parallel projection. Each case checks: no crash, a finite template matrix,
// finite pixels (float RGBA read back), a clear error where the input is
// invalid, and a sensible image: the stock image up to rounding where the
// peel changes nothing; where it is open, pixels differ from stock inside
// the template box's screen region only, and the image matches the CPU
// reference (vtkPeelDeformFilter through the stock ray caster) within the
// bounds of TestPeelVolumeMapperDeformReference. Each case prints one line.
#include "PeelTestExtreme.h"

#include "vtkPeelPhantomSource.h"

#include <limits>
#include <vector>

namespace
{
using peeltest::Check;
using peeltest::Compare;
using peeltest::Describe;

const double Direction[3] = { 0.2, -0.6, 1.0 };
const unsigned char Background[3] = { 26, 26, 38 };

// The stock image up to rounding (as TestPeelVolumeMapperStock measures it).
bool StockUpToRounding(const peeltest::Difference& d)
{
  return d.Valid && d.Max <= 2 && d.DiffFraction < 0.002;
}

// An open peel: the image differs from stock inside the template box's
// screen region and (up to rounding) nowhere else; it matches the CPU
// reference. Prints one line.
void CheckOpen(peeltest::Rig& rig, vtkImageData* peeled, vtkImageData* stock,
  const std::string& what, bool checkReference = true)
{
  int box[4];
  peeltest::TemplateScreenBox(rig.Renderer, rig.Peel, 2, box);
  const auto region = peeltest::CompareInBox(peeled, stock, box, 2);
  std::cout << what << ": vs stock " << Describe(Compare(peeled, stock)) << "; "
            << 100.0 * region.Inside << "% of the template box's screen region differ, "
            << 100.0 * region.Outside << "% elsewhere";
  Check(region.Inside > 0.05, what + ": the opening shows (pixels differ in the peel's region)");
  Check(region.Outside < 0.005, what + ": nothing changes outside the peel's region");
  if (checkReference)
  {
    auto reference = rig.RenderReference();
    const auto d = Compare(peeled, reference);
    std::cout << "; vs CPU reference " << Describe(d);
    Check(d.Valid && d.RMSE <= peeltest::ReferenceRMSEBound &&
        d.BlockRMSE <= peeltest::ReferenceBlockRMSEBound,
      what + ": the CPU reference within TestPeelVolumeMapperDeformReference's bounds");
  }
  std::cout << "\n";
}

void SetUp(peeltest::Rig& rig, vtkPeelPhantomSource* phantom)
{
  peeltest::PlaceOnSurface(rig.Peel, phantom, Direction, 0.5);
  rig.Peel->SetAngle(90.0);
  rig.Renderer->RemoveAllViewProps();
  rig.Renderer->AddVolume(rig.PeelVolume);
  peeltest::LookAt(rig.Renderer, phantom, 15.0, 30.0);
}

void Angles(peeltest::Rig& rig, vtkPeelPhantomSource* phantom)
{
  SetUp(rig, phantom);
  auto stock = rig.RenderStock();
  vtkSmartPointer<vtkImageData> at0, at180;
  for (double angle : { 0.0, 1e-6, 1e-3, 90.0, 179.999, 180.0 })
  {
    const std::string what = "angle " + std::to_string(angle);
    rig.Peel->SetAngle(angle);
    auto image = rig.RenderPeelChecked(what);
    rig.CheckNoMessages(what);
    if (angle == 0.0)
    {
      const auto d = Compare(image, stock);
      std::cout << what << ": vs stock " << Describe(d) << "\n";
      Check(StockUpToRounding(d), what + ": the stock image up to rounding");
    }
    else if (angle < 0.01)
    {
      // The nearest-point region mask (smooth regions off): grid points on
      // the box's +x face above the cut have their source just outside the
      // box (s_x = 1 + z sin(phi)), so they are "vacated", and the half
      // texel they stand for is empty. Only the template box's region
      // changes; smooth regions (the default) and the analytic peel give
      // the stock image.
      const auto smooth = Compare(image, stock);
      rig.Mapper->SmoothRegionsOff();
      auto nearest = rig.RenderPeelChecked(what + " nearest regions");
      rig.Mapper->SmoothRegionsOn();
      int box[4];
      peeltest::TemplateScreenBox(rig.Renderer, rig.Peel, 2, box);
      const auto region = peeltest::CompareInBox(nearest, stock, box, 2);
      const auto d = Compare(nearest, stock);
      rig.Mapper->SetSamplingModeToAnalytic();
      const auto analytic = Compare(rig.RenderPeelChecked(what + " analytic"), stock);
      rig.Mapper->SetSamplingModeToTemplate();
      std::cout << what << ": vs stock, nearest regions " << Describe(d) << " ("
                << 100.0 * region.Outside << "% outside the box's region); smooth regions "
                << Describe(smooth) << "; analytic " << Describe(analytic) << "\n";
      Check(region.Outside < 0.005, what + ": nothing changes outside the peel's region");
      if (angle < 1e-5)
      {
        Check(StockUpToRounding(smooth), what + ", smooth regions: the stock image up to rounding");
        Check(StockUpToRounding(analytic), what + ", analytic: the stock image up to rounding");
      }
      else
      {
        // At 1e-3 degrees the ray box has grown with the flap's motion, so
        // rays entering through a grown face sample at other depths: a
        // sampling phase, not the peel (it shrinks with the step;
        // docs/ACCURACY.md, "Image-test bounds").
        Check(smooth.Max <= 24 && smooth.DiffFraction < 0.03 && analytic.Max <= 24 &&
            analytic.DiffFraction < 0.03,
          what + ": smooth and analytic close to the stock image");
      }
    }
    else
    {
      CheckOpen(rig, image, stock, what);
    }
    if (angle == 0.0)
    {
      at0 = image;
    }
    else if (angle == 179.999)
    {
      at180 = image;
    }
    else if (angle == 180.0)
    {
      const auto d = Compare(image, at180);
      std::cout << "angle 180 vs 179.999: " << Describe(d) << "\n";
      Check(d.Valid && d.RMSE < 2.0, "180 and 179.999 degrees look alike");
      at180 = image;
    }
  }

  // Finite angles out of range are clamped; non-finite ones are rejected.
  rig.Peel->SetAngle(-30.0);
  auto image = rig.RenderPeelChecked("angle -30");
  auto d = Compare(image, at0);
  std::cout << "angle -30: clamped to " << rig.Peel->GetAngle() << ", vs angle 0 max " << d.Max
            << "\n";
  Check(rig.Peel->GetAngle() == 0.0 && d.Valid && d.Max == 0, "angle -30 renders as 0");
  rig.Peel->SetAngle(250.0);
  image = rig.RenderPeelChecked("angle 250");
  d = Compare(image, at180);
  std::cout << "angle 250: clamped to " << rig.Peel->GetAngle() << ", vs angle 180 max " << d.Max
            << "\n";
  Check(rig.Peel->GetAngle() == 180.0 && d.Valid && d.Max == 0, "angle 250 renders as 180");
  rig.CheckNoMessages("clamped angles");
  for (double bad : { std::nan(""), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity() })
  {
    rig.Peel->SetAngle(bad);
    const bool error = rig.Errors->CheckErrorMessage("angle") == 0;
    image = rig.RenderPeelChecked("angle " + std::to_string(bad));
    d = Compare(image, at180);
    std::cout << "angle " << bad << ": " << (error ? "rejected with an error" : "no error")
              << ", angle kept at " << rig.Peel->GetAngle() << ", vs angle 180 max " << d.Max
              << "\n";
    Check(error, "a non-finite angle is an error");
    Check(
      rig.Peel->GetAngle() == 180.0 && d.Valid && d.Max == 0, "a non-finite angle changes nothing");
  }
  rig.CheckNoMessages("angles");
}

void HalfExtents(peeltest::Rig& rig, vtkPeelPhantomSource* phantom)
{
  SetUp(rig, phantom);
  const double size = 47.0; // the volume's edge (48 points, spacing 1)
  auto stock = rig.RenderStock();
  double clipping[2];
  rig.Renderer->GetActiveCamera()->GetClippingRange(clipping);
  for (double factor : { 1e-6, 1e-3, 1.0, 1e3, 1e6 })
  {
    std::ostringstream name;
    name << "half extents " << factor << " x volume";
    const std::string what = name.str();
    rig.Peel->SetHalfExtents(factor * size, factor * size, factor * size);
    // As an interactor does: the clipping range from the props' bounds,
    // which hold the peel's box.
    rig.Renderer->RemoveAllViewProps();
    rig.Renderer->AddVolume(rig.PeelVolume);
    rig.Renderer->ResetCameraClippingRange();
    double range[2];
    rig.Renderer->GetActiveCamera()->GetClippingRange(range);
    auto image = rig.RenderPeelChecked(what);
    rig.CheckNoMessages(what);
    const vtkIdType foreground = peeltest::CountForeground(image, Background);
    std::cout << what << ": clipping range " << range[0] << " to " << range[1] << ", " << foreground
              << " foreground px\n";
    Check(foreground > 2000, what + ": the volume is still drawn");
    if (factor < 0.01)
    {
      const auto d = Compare(image, stock);
      std::cout << what << ": vs stock " << Describe(d) << "\n";
      Check(StockUpToRounding(d), what + ": the stock image up to rounding");
    }
    else
    {
      // The box holds the whole view: every pixel is "in the region".
      auto reference = rig.RenderReference();
      const auto d = Compare(image, reference);
      const auto s = Compare(image, stock);
      rig.Mapper->SetSamplingModeToAnalytic();
      const auto analytic = Compare(rig.RenderPeelChecked(what + " analytic"), reference);
      rig.Mapper->SetSamplingModeToTemplate();
      std::cout << what << ": vs stock " << Describe(s) << "; vs CPU reference " << Describe(d)
                << "; analytic vs CPU reference " << Describe(analytic) << "\n";
      Check(s.DiffFraction > 0.05, what + ": the peel changes the image");
      Check(analytic.Valid && analytic.RMSE <= peeltest::ReferenceRMSEBound &&
          analytic.BlockRMSE <= peeltest::ReferenceBlockRMSEBound,
        what + ", analytic: the CPU reference within TestPeelVolumeMapperDeformReference's bounds");
      // The template's texture coordinate (u + 1) / 2 holds u to about 6e-8
      // in float: with a box 1e6 times the volume that is a few voxels, so
      // the template path's cut and hinge move by up to that much there
      // (the bound: the value measured at 1e6 plus 20%, docs/ACCURACY.md).
      const double scale = factor >= 1e5 ? 1.9 : 1.0;
      Check(d.Valid && d.RMSE <= scale * peeltest::ReferenceRMSEBound &&
          d.BlockRMSE <= scale * peeltest::ReferenceBlockRMSEBound,
        what + ": the CPU reference within TestPeelVolumeMapperDeformReference's bounds");
    }
  }
  rig.Renderer->GetActiveCamera()->SetClippingRange(clipping);

  // Half extents no volume can render (beyond vtkPeel's 1e30): refused
  // when set, once, and the peel keeps the extents it had.
  for (double extent : { 1e300, 1e31 })
  {
    std::ostringstream name;
    name << "half extents " << extent;
    rig.Peel->SetHalfExtents(10.0, 10.0, 10.0);
    rig.Errors->Clear();
    rig.Peel->SetHalfExtents(extent, extent, extent);
    Check(
      rig.Errors->CheckErrorMessage("at most 1e+30") == 0 && rig.Peel->GetHalfExtents()[0] == 10.0,
      name.str() + ": refused when set, the extents kept");
    rig.RenderPeelChecked(name.str());
    Check(!rig.Errors->GetError(), name.str() + ": no error at render time");
  }

  // Positive half extents too small for this volume's float frame (its
  // scale underflows, or the texture-to-template matrix passes 1e30): a
  // clear error at render time, once, the stock image.
  for (double extent : { 1e-300, 1e-29 })
  {
    std::ostringstream name;
    name << "half extents " << extent;
    rig.Peel->SetHalfExtents(extent, extent, extent);
    auto image = rig.RenderPeelChecked(name.str());
    const bool error = rig.Errors->CheckErrorMessage("Rendering without the peel") == 0;
    const auto d = Compare(image, stock);
    std::cout << name.str() << ": " << (error ? "an error, " : "no error, ") << "vs stock max "
              << d.Max << "\n";
    Check(error, name.str() + ": a clear error");
    Check(d.Valid && d.Max == 0, name.str() + ": the stock image");
    // The error is given once, not every frame.
    rig.RenderPeel();
    Check(!rig.Errors->GetError(), name.str() + ": the error is not repeated every frame");
    // A usable frame again: the next unusable one is reported anew.
    rig.Peel->SetHalfExtents(10.0, 10.0, 10.0);
    rig.RenderPeel();
  }
  rig.CheckNoMessages("half extents");
}

void FixedMatrix(peeltest::Rig& rig, vtkPeelPhantomSource* phantom)
{
  SetUp(rig, phantom);
  rig.RenderPeel();
  vtkNew<vtkMatrix4x4> valid;
  valid->DeepCopy(rig.Peel->GetTemplateMatrix());
  rig.Peel->SetTemplateMatrix(valid);
  rig.Peel->SetOrientationModeToFixed();
  auto stock = rig.RenderStock();
  auto before = rig.RenderPeelChecked("fixed");
  CheckOpen(rig, before, stock, "fixed matrix (the view's)");

  struct Bad
  {
    const char* Name;
    int Row, Column;
    double Value;
    const char* Message;
  };
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (const Bad& bad : { Bad{ "singular (zero z column)", -1, 2, 0.0, "invertible" },
         Bad{ "NaN entry", 0, 1, nan, "finite" }, Bad{ "Inf translation", 1, 3, inf, "finite" },
         Bad{ "projective last row", 3, 2, 0.01, "affine" } })
  {
    vtkNew<vtkMatrix4x4> m;
    m->DeepCopy(valid);
    if (bad.Row < 0)
    {
      for (int r = 0; r < 3; ++r)
      {
        m->SetElement(r, bad.Column, bad.Value);
      }
    }
    else
    {
      m->SetElement(bad.Row, bad.Column, bad.Value);
    }
    rig.Peel->SetTemplateMatrix(m);
    const bool error = rig.Errors->CheckErrorMessage(bad.Message) == 0;
    auto image = rig.RenderPeelChecked(bad.Name);
    const auto d = Compare(image, before);
    std::cout << "fixed matrix, " << bad.Name << ": "
              << (error ? "rejected with an error" : "no error")
              << ", the previous matrix kept: vs before max " << d.Max << "\n";
    Check(error, std::string(bad.Name) + ": a clear error naming the problem");
    Check(d.Valid && d.Max == 0, std::string(bad.Name) + ": the previous fixed peel renders");
  }

  // Entries beyond vtkPeel's 1e30, which no volume can render: refused
  // when set, the previous matrix kept.
  {
    vtkNew<vtkMatrix4x4> m;
    m->DeepCopy(valid);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m->SetElement(r, c, valid->GetElement(r, c) * 1e37);
      }
    }
    rig.Peel->SetTemplateMatrix(valid);
    rig.RenderPeel();
    rig.Errors->Clear();
    rig.Peel->SetTemplateMatrix(m);
    Check(rig.Errors->CheckErrorMessage("within +-1e+30") == 0,
      "fixed matrix scaled by 1e37: refused when set");
    auto image = rig.RenderPeelChecked("fixed matrix scaled by 1e37");
    Check(!rig.Errors->GetError(), "fixed matrix scaled by 1e37: no error at render time");
    const auto d = Compare(image, before);
    Check(d.Valid && d.Max == 0, "fixed matrix scaled by 1e37: the previous fixed peel renders");
  }

  // Usable in double precision and within 1e30, but beyond the GPU's float
  // range for this volume (the inverse's entries pass 1e30).
  for (double scale : { 1e-37 })
  {
    vtkNew<vtkMatrix4x4> m;
    m->DeepCopy(valid);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        m->SetElement(r, c, valid->GetElement(r, c) * scale);
      }
    }
    std::ostringstream name;
    name << "fixed matrix scaled by " << scale;
    rig.Peel->SetTemplateMatrix(valid);
    rig.RenderPeel();
    rig.Peel->SetTemplateMatrix(m);
    const bool accepted = !rig.Errors->GetError();
    rig.Errors->Clear();
    rig.Renderer->ResetCameraClippingRange();
    auto image = rig.RenderPeelChecked(name.str());
    const bool error = rig.Errors->GetError();
    const std::string message = rig.Errors->GetErrorMessage();
    rig.Errors->Clear();
    const auto d = Compare(image, stock);
    std::cout << name.str() << ": " << (accepted ? "accepted" : "rejected") << ", render "
              << (error ? "error: " + message.substr(message.find("Rendering")) : "no error")
              << "; vs stock " << Describe(d) << "\n";
    Check(
      peeltest::CountForeground(image, Background) > 2000, name.str() + ": the volume is drawn");
    Check(error && message.find("float precision") != std::string::npos,
      name.str() + ": a clear error");
    Check(d.Valid && d.Max == 0, name.str() + ": the stock image");
  }
  rig.Peel->SetOrientationModeToViewDependent();
  rig.CheckNoMessages("fixed matrix");
}

void Views(peeltest::Rig& rig, vtkPeelPhantomSource* phantom)
{
  SetUp(rig, phantom);
  rig.Peel->SetAngle(100.0);
  rig.RenderPeel();
  double previousX[3];
  vtkMatrix4x4* m = rig.Peel->GetTemplateMatrix();
  for (int r = 0; r < 3; ++r)
  {
    previousX[r] = m->GetElement(r, 0);
  }
  const double* p0 = rig.Peel->GetSurfacePoint();
  const double* n = rig.Peel->GetNormal();
  vtkCamera* camera = rig.Renderer->GetActiveCamera();
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(camera);

  // Exactly along the normal: perspective, then parallel.
  for (bool parallel : { false, true })
  {
    const std::string what =
      std::string("view along the normal, ") + (parallel ? "parallel" : "perspective");
    camera->SetFocalPoint(p0[0], p0[1], p0[2]);
    camera->SetPosition(p0[0] + 120.0 * n[0], p0[1] + 120.0 * n[1], p0[2] + 120.0 * n[2]);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->OrthogonalizeViewUp();
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(30.0);
    rig.Renderer->ResetCameraClippingRange();
    auto stock = rig.RenderStock();
    auto image = rig.RenderPeelChecked(what);
    double x[3], dot = 0.0, kept = 0.0;
    for (int r = 0; r < 3; ++r)
    {
      x[r] = m->GetElement(r, 0);
    }
    const double sx = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    const double sp = std::sqrt(
      previousX[0] * previousX[0] + previousX[1] * previousX[1] + previousX[2] * previousX[2]);
    for (int r = 0; r < 3; ++r)
    {
      dot += x[r] / sx * n[r];
      kept += x[r] / sx * previousX[r] / sp;
    }
    std::cout << what << ": x axis . normal " << dot << ", x axis . previous x " << kept << "\n";
    Check(std::abs(dot) < 1e-9 && kept > 1.0 - 1e-9, what + ": the previous x axis is kept");
    CheckOpen(rig, image, stock, what);
  }
  camera->DeepCopy(saved);

  // The camera inside the template box: at its centre (inside the volume),
  // and above the surface (outside the volume), looking at the volume.
  const double* centre = phantom->GetDensityOutput()->GetCenter();
  vtkMatrix4x4* t = rig.Peel->GetTemplateMatrix();
  const double c[3] = { t->GetElement(0, 3), t->GetElement(1, 3), t->GetElement(2, 3) };
  const double depth = rig.Peel->GetDepth();
  const double above[3] = { p0[0] + 0.3 * depth * n[0] + 0.5, p0[1] + 0.3 * depth * n[1],
    p0[2] + 0.3 * depth * n[2] };
  for (int where = 0; where < 2; ++where)
  {
    const std::string what = where == 0 ? "camera at the template box's centre"
                                        : "camera in the template box above the surface";
    camera->SetPosition(where == 0 ? c : above);
    camera->SetFocalPoint(centre);
    camera->SetViewAngle(60.0);
    rig.Renderer->ResetCameraClippingRange();
    rig.Peel->SetAngle(0.0);
    auto stock = rig.RenderStock();
    auto closed = rig.RenderPeelChecked(what + ", angle 0");
    const auto d = Compare(closed, stock);
    rig.Peel->SetAngle(120.0);
    auto image = rig.RenderPeelChecked(what);
    auto reference = rig.RenderReference();
    const auto r = Compare(image, reference);
    const vtkIdType foreground = peeltest::CountForeground(image, Background);
    peeltest::Dump(image, "inside" + std::to_string(where) + "-peel");
    peeltest::Dump(reference, "inside" + std::to_string(where) + "-cpu");
    peeltest::Dump(stock, "inside" + std::to_string(where) + "-stock");
    std::cout << what << ": angle 0 vs stock " << Describe(d) << "; angle 120: " << foreground
              << " foreground px, vs stock " << Describe(Compare(image, stock))
              << ", vs CPU reference " << Describe(r) << "\n";
    Check(StockUpToRounding(d), what + ", angle 0: the stock image up to rounding");
    Check(foreground > 2000, what + ": the inside is drawn");
    // Right next to the cut surfaces their known GPU/CPU difference (the CPU
    // output interpolates across each cut, a ramp through other tissues'
    // colours, see TestPeelVolumeMapperDeformReference) fills the view: the
    // bound there is the measured close-up value plus 20% (docs/ACCURACY.md,
    // "Image-test bounds").
    const double scale = where == 0 ? 1.0 : 2.7;
    Check(r.Valid && r.RMSE <= scale * peeltest::ReferenceRMSEBound &&
        r.BlockRMSE <= scale * peeltest::ReferenceBlockRMSEBound,
      what + ": the CPU reference within TestPeelVolumeMapperDeformReference's bounds");
  }
  camera->DeepCopy(saved);

  // Parallel projection, oblique view.
  camera->ParallelProjectionOn();
  rig.Renderer->ResetCamera();
  rig.Peel->SetAngle(90.0);
  auto stock = rig.RenderStock();
  auto image = rig.RenderPeelChecked("parallel projection");
  CheckOpen(rig, image, stock, "parallel projection, oblique");
  camera->DeepCopy(saved);
  rig.CheckNoMessages("views");
}
}

int TestPeelVolumeMapperExtremeCases(int, char*[])
{
  auto phantom = peeltest::MakePhantom(48);
  peeltest::Rig rig(phantom, 96);
  Angles(rig, phantom);
  HalfExtents(rig, phantom);
  FixedMatrix(rig, phantom);
  Views(rig, phantom);
  return peeltest::Result();
}
