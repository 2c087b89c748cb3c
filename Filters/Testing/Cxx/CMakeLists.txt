vtk_add_test_cxx(PeelAwayFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPeel.cxx
  TestPeelCameraMath.cxx
  TestPeelCurl.cxx
  TestPeelDeformFilter.cxx
  TestPeelDeformFilterComponents.cxx
  TestPeelDeformFilterLimits.cxx
  TestPeelDeformFilterStreaming.cxx
  TestPeelFeatureField.cxx
  TestPeelMath.cxx
  TestPeelPhantomSource.cxx
  TestPeelPickMath.cxx
  TestPeelPlacementMath.cxx
  TestPeelReachMath.cxx
  TestPeelStack.cxx
  TestPeelStackMembership.cxx
  TestPeelTemplateSource.cxx
  TestPeelTransferFunction2D.cxx)
vtk_test_cxx_executable(PeelAwayFiltersCxxTests tests)
# Shared test helpers (Testing/Cxx: PeelTestCheck.h).
target_link_libraries(PeelAwayFiltersCxxTests PRIVATE PeelAway::TestingHelpers)
