# The plugin: three modules (PeelAwayFilters and PeelAwayRendering:
# PeelAway's Filters and Rendering sources, with the filters' proxies;
# PeelAwayRepresentations: the Peel Volume representation, its proxy and
# the server side of its surface pick), the Python helper for that pick
# (peelaway_paraview.py),
# the Qt client's panel widget for placing a peel on the rendered surface
# (Qt), and its tests (Testing).
set(peelaway_ui_interfaces)
set(peelaway_ui_sources)
if (PARAVIEW_USE_QT)
  find_package(Qt5 REQUIRED COMPONENTS Widgets)
  paraview_plugin_add_property_widget(
    KIND GROUP_WIDGET
    TYPE "PeelSurfacePlacement"
    CLASS_NAME pqPeelSurfacePlacementWidget
    INTERFACES peelaway_ui_interfaces
    SOURCES peelaway_ui_sources)
  list(APPEND peelaway_ui_sources
    Qt/pqPeelSurfacePlacementWidget.cxx
    Qt/pqPeelSurfacePlacementWidget.h)
endif ()

paraview_add_plugin(PeelAway
  VERSION "1.0"
  MODULES PeelAway::Filters PeelAway::Rendering PeelAway::Representations
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayFilters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayRendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayRepresentations/vtk.module"
  UI_INTERFACES ${peelaway_ui_interfaces}
  SOURCES ${peelaway_ui_sources}
  PYTHON_MODULES peelaway_paraview.py
  XML_DOCUMENTATION OFF
  # The module's own C++ tests belong to the VTK build, not to the plugin.
  MODULE_ARGS TEST_DIRECTORY_NAME NONE)

if (PARAVIEW_USE_QT)
  target_include_directories(PeelAway PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Qt")
  target_link_libraries(PeelAway PRIVATE ParaView::pqApplicationComponents Qt5::Widgets)
  # Only the plugin's own target has Qt classes (the widget and its
  # generated interface).
  set_target_properties(PeelAway PROPERTIES AUTOMOC ON)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
