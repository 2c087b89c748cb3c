# Benchmark programs: run by hand, never by ctest (timings are not tests).
add_executable(BenchPeelTemplateSource BenchPeelTemplateSource.cxx)
target_link_libraries(BenchPeelTemplateSource PRIVATE PeelAway::Filters VTK::CommonCore VTK::CommonSystem)

add_executable(BenchPeelVolumeMapper BenchPeelVolumeMapper.cxx)
target_link_libraries(BenchPeelVolumeMapper PRIVATE
  PeelAway::Rendering PeelAway::Filters VTK::CommonSystem VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchPeelVolumeMapper
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
