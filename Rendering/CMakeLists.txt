include("${CMAKE_CURRENT_SOURCE_DIR}/PeelAwayRenderingFiles.cmake")
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS peelaway_rendering_shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(PeelAway::Rendering
  CLASSES ${peelaway_rendering_classes}
  PRIVATE_CLASSES ${peelaway_rendering_private_classes}
  SOURCES ${shader_sources} ${peelaway_rendering_private_sources}
  PRIVATE_HEADERS ${shader_headers} ${peelaway_rendering_private_headers})
