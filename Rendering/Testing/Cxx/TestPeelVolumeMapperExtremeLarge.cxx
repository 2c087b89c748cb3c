// The large extreme cases, in their own test so that CI can label
// or skip them: a 512^3 volume (128 MiB of unsigned char) rendered a few
// times in a 64x64 window, and a 512^3 template (2 GiB of RGBA32F, more than
// llvmpipe and many GPUs take in one 3D texture). Each prints one line with
// its timings.
#include "PeelTestExtreme.h"

#include <chrono>

namespace
{
struct Timer
{
  std::chrono::steady_clock::time_point Start, Stop;
  void StartTimer() { this->Start = std::chrono::steady_clock::now(); }
  void StopTimer() { this->Stop = std::chrono::steady_clock::now(); }
  double GetElapsedTime() const
  {
    return std::chrono::duration<double>(this->Stop - this->Start).count();
  }
};
}

int TestPeelVolumeMapperExtremeLarge(int, char*[])
{
  using peeltest::Check;
  Timer timer;

  // A 512^3 volume: no crash, finite pixels, closed peel = stock up to
  // rounding, an open peel shows.
  {
    timer.StartTimer();
    auto phantom = peeltest::MakePhantom(512);
    timer.StopTimer();
    const double make = timer.GetElapsedTime();
    peeltest::Rig rig(phantom, 64);
    const double direction[3] = { 0.2, -0.6, 1.0 };
    peeltest::PlaceOnSurface(rig.Peel, phantom, direction, 0.5);
    rig.Mapper->SetSampleDistance(2.0);
    rig.StockMapper->SetSampleDistance(2.0);
    peeltest::LookAt(rig.Renderer, phantom, 15.0, 30.0);
    timer.StartTimer();
    auto stock = rig.RenderStock();
    timer.StopTimer();
    const double stockTime = timer.GetElapsedTime();
    rig.Peel->SetAngle(0.0);
    timer.StartTimer();
    auto closed = rig.RenderPeelChecked("512^3, angle 0");
    timer.StopTimer();
    const double peelTime = timer.GetElapsedTime();
    rig.Peel->SetAngle(90.0);
    auto open = rig.RenderPeelChecked("512^3, angle 90");
    const auto d = peeltest::Compare(closed, stock);
    const auto o = peeltest::Compare(open, stock);
    std::cout << "512^3 volume: phantom " << make << " s, first stock render " << stockTime
              << " s, first peel render " << peelTime << " s; angle 0 vs stock "
              << peeltest::Describe(d) << "; angle 90 vs stock " << peeltest::Describe(o) << "\n";
    // Rounding in a few pixels (docs/ACCURACY.md, "Image-test bounds").
    Check(d.Valid && d.DiffFraction < 0.01 && d.BlockRMSE < 0.2,
      "512^3, angle 0: the stock image up to rounding");
    Check(o.DiffFraction > 0.02, "512^3, angle 90: the peel shows");
    rig.CheckNoMessages("512^3 volume");
  }

  // A 512^3 template: generated on the CPU (2 GiB), then either uploaded or
  // refused with a clear error, the volume rendering without the peel.
  {
    auto phantom = peeltest::MakePhantom(48);
    peeltest::Rig rig(phantom, 64);
    const double direction[3] = { 0.2, -0.6, 1.0 };
    peeltest::PlaceOnSurface(rig.Peel, phantom, direction, 0.5);
    peeltest::LookAt(rig.Renderer, phantom, 15.0, 30.0);
    auto stock = rig.RenderStock();
    auto at64 = rig.RenderPeelChecked("template 64");
    rig.Peel->SetTemplateResolution(512, 512, 512);
    timer.StartTimer();
    rig.Peel->GetTemplate();
    timer.StopTimer();
    const double generate = timer.GetElapsedTime();
    timer.StartTimer();
    auto image = rig.RenderPeelChecked("template 512");
    timer.StopTimer();
    const bool error = rig.Errors->GetError();
    const std::string message = rig.Errors->GetErrorMessage();
    rig.Errors->Clear();
    const auto vsStock = peeltest::Compare(image, stock);
    const auto vs64 = peeltest::Compare(image, at64);
    std::cout << "template 512^3: generated in " << generate << " s, render "
              << timer.GetElapsedTime() << " s, "
              << (error ? "refused: " + message.substr(message.find(": ") + 2) : "uploaded")
              << "; vs stock " << peeltest::Describe(vsStock) << "; vs the 64^3 template "
              << peeltest::Describe(vs64) << "\n";
    if (error)
    {
      Check(message.find("peel template") != std::string::npos, "template 512: a clear error");
      Check(vsStock.Valid && vsStock.Max == 0, "template 512 refused: the stock image");
      // The error is given once.
      rig.RenderPeel();
      Check(!rig.Errors->GetError(), "template 512: the error is not repeated every frame");
    }
    else
    {
      Check(vs64.Valid && vs64.BlockRMSE < 1.0, "template 512: the image of the 64^3 template");
    }
    // Back to 64^3: the peel renders again.
    rig.Peel->SetTemplateResolution(64, 64, 64);
    auto again = rig.RenderPeelChecked("template 64 again");
    Check(peeltest::Compare(again, at64).Max == 0, "template 64 again: the peel is back");
    rig.CheckNoMessages("template 512");
  }
  return peeltest::Result();
}
