# A standalone project that uses an installed PeelAway:
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=<prefix>
# PeelAway's own build also adds it (PEELAWAY_BUILD_EXAMPLES), on the
# targets it has just defined.
cmake_minimum_required(VERSION 3.13)
project(PeelAwayExamples LANGUAGES C CXX)

if (NOT TARGET PeelAway::Filters)
  find_package(PeelAway REQUIRED)
endif ()
# PeelViewer's own needs besides PeelAway's: the reader, the PNG writer, the
# camera style, the sliders, text, and the OpenGL and X window factories
# (RenderingUI implements vtkRenderWindowInteractor for X).
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel IOImage InteractionStyle
  InteractionWidgets RenderingCore RenderingFreeType RenderingOpenGL2
  RenderingUI RenderingVolume RenderingVolumeOpenGL2)

add_executable(PeelTemplateInfo PeelTemplateInfo.cxx)
target_link_libraries(PeelTemplateInfo PRIVATE PeelAway::Filters VTK::CommonCore VTK::CommonDataModel)

add_executable(PeelViewer PeelViewer.cxx)
# std::filesystem for file checks and absolute paths.
target_compile_features(PeelViewer PRIVATE cxx_std_17)
target_link_libraries(PeelViewer PRIVATE
  PeelAway::Interaction PeelAway::Rendering PeelAway::Filters ${VTK_LIBRARIES})
# Registers the object factories (OpenGL render window and volume mapper,
# X interactor, FreeType text) that the program only reaches through New().
vtk_module_autoinit(TARGETS PeelViewer
  MODULES ${VTK_LIBRARIES} PeelAway::Filters PeelAway::Rendering PeelAway::Interaction)
