# The API-sequence fuzzer (docs/RELIABILITY.md): built with the tests; the
# corpus of sequences that once failed is replayed by a CTest test.
if (NOT BUILD_TESTING)
  return ()
endif ()

add_executable(PeelApiFuzz PeelApiFuzz.cxx)
target_link_libraries(PeelApiFuzz PRIVATE PeelAway::Rendering PeelAway::Interaction
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingUI VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle VTK::InteractionWidgets)
target_include_directories(PeelApiFuzz PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")
vtk_module_autoinit(TARGETS PeelApiFuzz MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)

add_test(NAME PeelAway-ApiFuzzCorpus
  COMMAND PeelApiFuzz --corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
set_tests_properties(PeelAway-ApiFuzzCorpus PROPERTIES TIMEOUT 600)
