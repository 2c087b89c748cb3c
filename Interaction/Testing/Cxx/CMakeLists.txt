# Interaction replays under Xvfb (Debian's VTK is built for X only). The
# image baseline is in ../Data/Baseline; threshold 0.05 (vtkTesting's
# thresholded error, against VTK's default of 0.15).
vtk_add_test_cxx(PeelAwayInteractionCxxTests tests
  TestPeelWidget.cxx)
vtk_test_cxx_executable(PeelAwayInteractionCxxTests tests RENDERING_FACTORY)
# Shared test helpers (PeelTestCheck.h, PeelTestScene.h).
target_include_directories(PeelAwayInteractionCxxTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Cxx"
  "${PROJECT_SOURCE_DIR}/Rendering/Testing/Cxx")
