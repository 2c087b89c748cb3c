# The sources of PeelAway's Filters module, compiled again for ParaView's
# VTK (9.2): the same classes and headers (Filters/PeelAwayFiltersFiles.cmake), so
# that the plugin's filters are the VTK build's. LIBRARY_NAME stays
# PeelAwayFilters because the sources include PeelAwayFiltersModule.h.
get_filename_component(peelaway_filters_dir
  "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Filters" ABSOLUTE)

include("${peelaway_filters_dir}/PeelAwayFiltersFiles.cmake")
set(sources)
set(headers)
foreach (class IN LISTS peelaway_filters_classes)
  list(APPEND sources "${peelaway_filters_dir}/${class}.cxx")
  list(APPEND headers "${peelaway_filters_dir}/${class}.h")
endforeach ()
set(nowrap_headers)
foreach (header IN LISTS peelaway_filters_nowrap_headers)
  list(APPEND nowrap_headers "${peelaway_filters_dir}/${header}")
endforeach ()
set(private_headers)
foreach (header IN LISTS peelaway_filters_private_headers)
  list(APPEND private_headers "${peelaway_filters_dir}/${header}")
endforeach ()

vtk_module_add_module(PeelAway::Filters
  SOURCES ${sources}
  HEADERS ${headers}
  NOWRAP_HEADERS ${nowrap_headers}
  PRIVATE_HEADERS ${private_headers})
# The headers are not in this folder: the module, its client-server
# wrapping and the plugin find them there.
vtk_module_include(PeelAway::Filters PUBLIC "$<BUILD_INTERFACE:${peelaway_filters_dir}>")
# vtkPeelMath.h is a public, VTK-free header built on GLM.
vtk_module_link(PeelAway::Filters PUBLIC glm::glm)

# The proxies for the module's classes: the Peel, the template and phantom
# sources and the Peel Deform filter.
paraview_add_server_manager_xmls(
  XMLS PeelAway.xml)
