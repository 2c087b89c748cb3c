# GL tests: run under Xvfb (Debian's VTK is built for X only).
vtk_add_test_cxx(PeelAwayRenderingCxxTests no_valid_tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPeelVolumeMapperStock.cxx)
vtk_test_cxx_executable(PeelAwayRenderingCxxTests no_valid_tests RENDERING_FACTORY)
