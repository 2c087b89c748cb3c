# Benchmark programs: run by hand, never by ctest (timings are not tests).
add_executable(BenchPeelTemplateSource BenchPeelTemplateSource.cxx)
target_link_libraries(BenchPeelTemplateSource PRIVATE PeelAway::Filters VTK::CommonCore VTK::CommonSystem)
