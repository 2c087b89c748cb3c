vtk_add_test_cxx(PeelAwayFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPeel.cxx
  TestPeelCameraMath.cxx
  TestPeelCurl.cxx
  TestPeelDeformFilter.cxx
  TestPeelDeformFilterStreaming.cxx
  TestPeelFeatureField.cxx
  TestPeelMath.cxx
  TestPeelPhantomSource.cxx
  TestPeelPickMath.cxx
  TestPeelPlacementMath.cxx
  TestPeelReachMath.cxx
  TestPeelStack.cxx
  TestPeelStackMembership.cxx
  TestPeelTemplateSource.cxx)
vtk_test_cxx_executable(PeelAwayFiltersCxxTests tests)
# Shared test helpers (PeelTestCheck.h).
target_include_directories(PeelAwayFiltersCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
