// Median generation time of vtkPeelTemplateSource at several resolutions.
//
// Usage: BenchPeelTemplateSource [repetitions]
// Each repetition changes the angle (as an animation does), so every update
// regenerates the whole template.
#include "vtkNew.h"
#include "vtkPeelTemplateSource.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char* argv[])
{
  const int repetitions = argc > 1 ? std::max(3, std::atoi(argv[1])) : 21;
  std::printf("SMP backend: %s, threads: %d\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("%10s %12s %12s %12s\n", "resolution", "median_ms", "min_ms", "Mpoints/s");
  for (int resolution : { 32, 64, 128, 256 })
  {
    vtkNew<vtkPeelTemplateSource> source;
    source->SetResolution(resolution, resolution, resolution);
    source->SetAngle(5.0);
    source->Update(); // allocate once, as an animation would
    std::vector<double> times;
    for (int r = 0; r < repetitions; ++r)
    {
      source->SetAngle(10.0 + 160.0 * r / repetitions);
      const double start = vtkTimerLog::GetUniversalTime();
      source->Update();
      times.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
    }
    std::sort(times.begin(), times.end());
    const double median = times[times.size() / 2];
    const double points = static_cast<double>(resolution) * resolution * resolution;
    std::printf(
      "%10d %12.3f %12.3f %12.1f\n", resolution, median, times.front(), points / (median * 1e3));
  }
  return 0;
}
