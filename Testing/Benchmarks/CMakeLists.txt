# Benchmark programs: run by hand, never by ctest (timings are not tests).
add_executable(BenchPeelTemplateSource BenchPeelTemplateSource.cxx)
target_link_libraries(BenchPeelTemplateSource PRIVATE PeelAway::Filters VTK::CommonCore VTK::CommonSystem)

add_executable(BenchPeelVolumeMapper BenchPeelVolumeMapper.cxx)
target_link_libraries(BenchPeelVolumeMapper PRIVATE PeelAway::TestingHelpers
  PeelAway::Rendering PeelAway::Filters VTK::CommonSystem VTK::ImagingCore VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchPeelVolumeMapper
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# Image error against frame time for every sampling configuration
# (docs/ACCURACY.md is made from its CSV by Scripts/peel_accuracy_report.py).
add_executable(BenchPeelAccuracy BenchPeelAccuracy.cxx)
target_link_libraries(BenchPeelAccuracy PRIVATE PeelAway::TestingHelpers
  PeelAway::Interaction PeelAway::Rendering PeelAway::Filters VTK::CommonSystem VTK::IOImage
  VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchPeelAccuracy
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# Features of interest: visibility of automatically revealed features,
# placement time, and the cost of feature-aligned peels.
add_executable(BenchPeelFeaturePlacement BenchPeelFeaturePlacement.cxx)
target_link_libraries(BenchPeelFeaturePlacement PRIVATE PeelAway::TestingHelpers
  PeelAway::Rendering PeelAway::Filters VTK::CommonSystem VTK::IOImage
  VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchPeelFeaturePlacement
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
