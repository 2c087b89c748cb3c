# The PeelAway ParaView plugin, laid out as ParaView's example plugins are:
# this project, and in Plugin/ the paraview.plugin file, the plugin
# (CMakeLists.txt), its module (PeelAwayFilters: the Filters module's
# sources built against ParaView 5.11's own VTK, 9.2, and the proxies' XML)
# and its tests (Testing, run with `ctest --test-dir <build>`). It has a
# build directory of its own: Scripts/peelaway.sh plugin unpacks Debian's
# paraview packages into build-paraview/root (python3-paraview conflicts
# with python3-vtk9, so they are never installed) and configures this
# project in build-paraview/build with
#   -DParaView_DIR=<root>/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
#   -DPEELAWAY_PYTHONPATH=<the VTK build>/lib/python3/dist-packages
cmake_minimum_required(VERSION 3.12)
project(PeelAwayParaView LANGUAGES C CXX)

# The server-side components, and the Qt client's (the panel widget that
# places a peel on the rendered surface), which need Qt's development files
# (Debian's qtbase5-dev, libqt5opengl5-dev, libqt5svg5-dev, qttools5-dev).
find_package(ParaView REQUIRED COMPONENTS
  RemotingServerManager RemotingApplication RemotingViews VTKExtensionsCore ProcessXML
  WrapClientServer pqApplicationComponents)
find_package(glm REQUIRED)
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
option(BUILD_TESTING "Register the plugin's tests (pvpython, pvbatch, paraview)" ON)
if (BUILD_TESTING)
  enable_testing()
endif ()

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(PLUGINS ${plugins})
