# Interaction replays under Xvfb (Debian's VTK is built for X only).
# The image baseline is in ../Data/Baseline. Testing/Cxx/PeelRegressionTest.h
# compares with vtkTesting (thresholded error 0.05, against VTK's default of
# 0.15) and bounds the pixels too: RMSE 0.5, at most 1% of the pixels differ.
vtk_add_test_cxx(PeelAwayInteractionCxxTests tests
  TestPeelWidget.cxx
  TestPeelWidgetMultiplePeels.cxx)
# Checks of state only, no image.
vtk_add_test_cxx(PeelAwayInteractionCxxTests tests
  NO_VALID
  TestPeelPatientSpace.cxx
  TestPeelSharedStack.cxx)
vtk_test_cxx_executable(PeelAwayInteractionCxxTests tests RENDERING_FACTORY)
# Shared test helpers (Testing/Cxx: PeelTestCheck.h, PeelTestScene.h,
# PeelRegressionTest.h); PeelEventReplay.h and PeelWidgetScene.h, here, are
# this module's own.
target_link_libraries(PeelAwayInteractionCxxTests PRIVATE PeelAway::TestingHelpers)
