# The same module as the VTK build (Filters/vtk.module and its sources).
get_filename_component(peelaway_root "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
paraview_add_plugin(PeelAway
  VERSION "1.0"
  MODULES PeelAway::Filters
  MODULE_FILES "${peelaway_root}/Filters/vtk.module"
  SERVER_MANAGER_XML PeelAway.xml
  XML_DOCUMENTATION OFF
  # The module's tests belong to the VTK build, not to the plugin.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE)
