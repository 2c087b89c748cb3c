# The sources of PeelAway's Rendering module, compiled again for ParaView's
# VTK (9.2): the same classes, private helpers and GLSL
# (Rendering/PeelAwayRenderingFiles.cmake), so that the plugin's volume
# mapper is the VTK build's. LIBRARY_NAME stays PeelAwayRendering because the
# sources include PeelAwayRenderingModule.h.
get_filename_component(peelaway_rendering_dir
  "${CMAKE_CURRENT_SOURCE_DIR}/../../../../Rendering" ABSOLUTE)

include("${peelaway_rendering_dir}/PeelAwayRenderingFiles.cmake")
set(sources)
set(headers)
foreach (class IN LISTS peelaway_rendering_classes)
  list(APPEND sources "${peelaway_rendering_dir}/${class}.cxx")
  list(APPEND headers "${peelaway_rendering_dir}/${class}.h")
endforeach ()
set(private_headers)
foreach (class IN LISTS peelaway_rendering_private_classes)
  list(APPEND sources "${peelaway_rendering_dir}/${class}.cxx")
  list(APPEND private_headers "${peelaway_rendering_dir}/${class}.h")
endforeach ()
foreach (source IN LISTS peelaway_rendering_private_sources)
  list(APPEND sources "${peelaway_rendering_dir}/${source}")
endforeach ()
foreach (header IN LISTS peelaway_rendering_private_headers)
  list(APPEND private_headers "${peelaway_rendering_dir}/${header}")
endforeach ()
foreach (shader_file IN LISTS peelaway_rendering_shader_files)
  vtk_encode_string(
    INPUT         "${peelaway_rendering_dir}/${shader_file}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND sources "${source}")
  list(APPEND private_headers "${header}")
endforeach ()

vtk_module_add_module(PeelAway::Rendering
  SOURCES ${sources}
  HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
# The headers are not in this folder: the module, its client-server
# wrapping and the plugin find them there.
vtk_module_include(PeelAway::Rendering PUBLIC "$<BUILD_INTERFACE:${peelaway_rendering_dir}>")
