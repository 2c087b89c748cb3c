# libFuzzer targets (PEELAWAY_FUZZ, clang only). The libraries are built with
# -fsanitize=fuzzer-no-link (coverage for libFuzzer) next to the sanitizers
# set at the top level; only the fuzz targets link libFuzzer's main.
#
#   build-fuzz/bin/PeelFuzz -max_total_time=60 <copy of Testing/Fuzz/corpus/PeelFuzz>
#   build-fuzz/bin/PeelMathFuzz -max_total_time=30 <copy of Testing/Fuzz/corpus/PeelMathFuzz>
#
# libFuzzer writes new inputs into the first corpus directory: give it a
# copy, not the one in the source tree.
add_executable(PeelFuzz PeelFuzz.cxx)
target_link_libraries(PeelFuzz PRIVATE PeelAway::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel)
target_link_options(PeelFuzz PRIVATE -fsanitize=fuzzer)

# The VTK-free math of vtkPeelMath.h and vtkPeelPickMath.h (header-only).
add_executable(PeelMathFuzz PeelMathFuzz.cxx)
target_link_libraries(PeelMathFuzz PRIVATE PeelAway::Filters)
target_link_options(PeelMathFuzz PRIVATE -fsanitize=fuzzer)

if (BUILD_TESTING)
  # The seed corpus, run once as a regression test (no fuzzing).
  file(GLOB peelaway_fuzz_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/PeelFuzz/*")
  add_test(NAME PeelAway-FuzzCorpus COMMAND PeelFuzz ${peelaway_fuzz_seeds})
  file(GLOB peelaway_math_fuzz_seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/PeelMathFuzz/*")
  add_test(NAME PeelAway-MathFuzzCorpus COMMAND PeelMathFuzz ${peelaway_math_fuzz_seeds})
endif ()
