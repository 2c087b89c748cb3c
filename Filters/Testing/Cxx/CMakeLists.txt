vtk_add_test_cxx(PeelAwayFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPeel.cxx
  TestPeelDeformFilter.cxx
  TestPeelMath.cxx
  TestPeelPhantomSource.cxx
  TestPeelTemplateSource.cxx)
vtk_test_cxx_executable(PeelAwayFiltersCxxTests tests)
