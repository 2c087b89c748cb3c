# The plugin: three modules (PeelAwayFilters and PeelAwayRendering:
# PeelAway's Filters and Rendering sources, with the filters' proxies;
# PeelAwayRepresentations: the Peel Volume representation and its proxy)
# and its tests (Testing).
paraview_add_plugin(PeelAway
  VERSION "1.0"
  MODULES PeelAway::Filters PeelAway::Rendering PeelAway::Representations
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayFilters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayRendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayRepresentations/vtk.module"
  XML_DOCUMENTATION OFF
  # The module's own C++ tests belong to the VTK build, not to the plugin.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
