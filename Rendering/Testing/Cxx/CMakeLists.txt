# GL tests: run under Xvfb (Debian's VTK is built for X only).
# Image baselines are in ../Data/Baseline. Testing/Cxx/PeelRegressionTest.h
# compares with vtkTesting (thresholded error 0.05, against VTK's default of
# 0.15) and bounds the pixels too: RMSE 0.5, at most 1% of the pixels differ.
vtk_add_test_cxx(PeelAwayRenderingCxxTests tests
  TestPeelFeaturePlacementColin27.cxx
  TestPeelVolumeMapperBinaryMask.cxx
  TestPeelVolumeMapperClipping.cxx
  TestPeelVolumeMapperComponents.cxx
  TestPeelVolumeMapperCropping.cxx
  TestPeelVolumeMapperCurl.cxx
  TestPeelVolumeMapperFeature.cxx
  TestPeelVolumeMapperGradientOpacity.cxx
  TestPeelVolumeMapperIsosurface.cxx
  TestPeelVolumeMapperJittering.cxx
  TestPeelVolumeMapperMaximumIntensity.cxx
  TestPeelVolumeMapperMultiplePeels.cxx
  TestPeelVolumeMapperOutside.cxx
  TestPeelVolumeMapperPeeledTransferFunction.cxx
  TestPeelVolumeMapperReductions.cxx
  TestPeelVolumeMapperSlice.cxx
  TestPeelVolumeMapperTransferFunction2D.cxx
  TestPeelVolumeMapperViews.cxx)
vtk_add_test_cxx(PeelAwayRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPeelFeaturePlacement.cxx
  TestPeelPickerBadInput.cxx
  TestPeelPickerDataCoordinates.cxx
  TestPeelPickerMaximumIntensity.cxx
  TestPeelPickerSharedPeel.cxx
  TestPeelVolumeMapperAnalytic.cxx
  TestPeelVolumeMapperAnimation.cxx
  TestPeelVolumeMapperBadInput.cxx
  TestPeelVolumeMapperDeformReference.cxx
  TestPeelVolumeMapperDrawProblems.cxx
  TestPeelVolumeMapperExtremeCases.cxx
  TestPeelVolumeMapperExtremeInputs.cxx
  TestPeelVolumeMapperFallback.cxx
  TestPeelVolumeMapperFeatureBadInput.cxx
  TestPeelVolumeMapperLights.cxx
  TestPeelVolumeMapperNoFloatTextures.cxx
  TestPeelVolumeMapperParity.cxx
  TestPeelVolumeMapperRelease.cxx
  TestPeelVolumeMapperSamples.cxx
  TestPeelVolumeMapperShaderFeatures.cxx
  TestPeelVolumeMapperShaderHooks.cxx
  TestPeelVolumeMapperSharedWindows.cxx
  TestPeelVolumeMapperStock.cxx
  TestPeelVolumeMapperUniformTable.cxx
  TestPeelVolumeMapperUserShader.cxx)
# The large extreme cases (a 512^3 volume, a 512^3 template: about 3 GiB of
# memory) have their own test and label, so that CI can skip them with
# ctest -LE PeelAwayLarge.
vtk_add_test_cxx(PeelAwayRenderingCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestPeelVolumeMapperExtremeLarge.cxx)
vtk_test_cxx_executable(PeelAwayRenderingCxxTests tests RENDERING_FACTORY)
set_property(TEST PeelAway::RenderingCxx-TestPeelVolumeMapperExtremeLarge APPEND
  PROPERTY LABELS PeelAwayLarge)
# Shared test helpers (Testing/Cxx: PeelTestCheck.h, PeelTestScene.h,
# PeelRegressionTest.h, PeelVisibility.h); PeelShaderRecorder.h and
# PeelTestExtreme.h, here, are this module's own.
target_link_libraries(PeelAwayRenderingCxxTests PRIVATE PeelAway::TestingHelpers)
