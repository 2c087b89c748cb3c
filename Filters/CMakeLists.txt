include("${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayFiltersFiles.cmake")

vtk_module_add_module(PeelAway::Filters
  CLASSES ${peelaway_filters_classes}
  NOWRAP_HEADERS ${peelaway_filters_nowrap_headers}
  PRIVATE_HEADERS ${peelaway_filters_private_headers})
vtk_module_link(PeelAway::Filters PUBLIC glm::glm)
