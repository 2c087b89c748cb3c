# The plugin: one module (PeelAwayFilters: PeelAway's Filters sources and
# the proxies' XML) and its tests (Testing).
paraview_add_plugin(PeelAway
  VERSION "1.0"
  MODULES PeelAway::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayFilters/vtk.module"
  XML_DOCUMENTATION OFF
  # The module's own C++ tests belong to the VTK build, not to the plugin.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
