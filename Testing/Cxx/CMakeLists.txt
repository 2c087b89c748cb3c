# The C++ helpers that several modules' tests and the benchmarks share
# (header only): PeelTestCheck.h (failure counting), PeelTestScene.h (the
# phantom scene), PeelTestPanels.h (side-by-side panels on that scene),
# PeelRegressionTest.h (baseline comparison) and
# PeelVisibility.h (feature visibility). Consumers link this target rather
# than naming this folder as an include path; each consumer links the
# PeelAway and VTK modules that the headers it includes need.
add_library(PeelAwayTestingHelpers INTERFACE)
target_include_directories(PeelAwayTestingHelpers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
add_library(PeelAway::TestingHelpers ALIAS PeelAwayTestingHelpers)
