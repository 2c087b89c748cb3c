# Interaction replays under Xvfb (Debian's VTK is built for X only).
# The image baseline is in ../Data/Baseline. Rendering/Testing/Cxx/PeelRegressionTest.h
# compares with vtkTesting (thresholded error 0.05, against VTK's default of
# 0.15) and bounds the pixels too: RMSE 0.5, at most 1% of the pixels differ.
vtk_add_test_cxx(PeelAwayInteractionCxxTests tests
  TestPeelWidget.cxx
  TestPeelWidgetMultiplePeels.cxx)
# Checks of state only, no image.
vtk_add_test_cxx(PeelAwayInteractionCxxTests tests
  NO_VALID
  TestPeelSharedStack.cxx)
vtk_test_cxx_executable(PeelAwayInteractionCxxTests tests RENDERING_FACTORY)
# Shared test helpers (PeelTestCheck.h, PeelTestScene.h).
target_include_directories(PeelAwayInteractionCxxTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Cxx"
  "${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx")
