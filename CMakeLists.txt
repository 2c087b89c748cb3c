cmake_minimum_required(VERSION 3.13)
project(PeelAway VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PEELAWAY_WRAP_PYTHON "Build the peelaway Python package" ON)
option(PEELAWAY_BUILD_EXAMPLES "Build the C++ examples (Examples/Cxx)" ON)
option(PEELAWAY_BUILD_BENCHMARKS "Build the benchmark programs (Testing/Benchmarks)" ON)
option(PEELAWAY_SANITIZE
  "Build PeelAway's own targets (not VTK) with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PEELAWAY_FUZZ "Build the libFuzzer targets in Testing/Fuzz (needs clang)" OFF)

# Sanitizers for PeelAway's libraries, tests and tools only: VTK comes from
# Debian prebuilt, so these flags never reach it. Reports are fatal
# (-fno-sanitize-recover), so a test that trips one fails.
set(peelaway_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=undefined)
if (PEELAWAY_SANITIZE OR PEELAWAY_FUZZ)
  add_compile_options(${peelaway_sanitize_flags})
  add_link_options(-fsanitize=address,undefined)
endif ()
if (PEELAWAY_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PEELAWAY_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang.")
  endif ()
  # Coverage instrumentation of everything PeelAway builds; libFuzzer's main
  # is linked into the fuzz targets only (Testing/Fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif ()

# Debian's VTK links some components against MPI; find it first so that the
# imported targets resolve.
find_package(MPI COMPONENTS C QUIET)
# The VTK modules the PeelAway libraries link (exported to PeelAwayConfig)
# and those only the tests, examples and wrapping need.
set(peelaway_vtk_runtime_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  CommonTransforms ImagingGeneral InteractionWidgets RenderingCore RenderingOpenGL2
  RenderingVolume RenderingVolumeOpenGL2)
set(peelaway_vtk_components ${peelaway_vtk_runtime_components}
  ImagingCore IOImage InteractionStyle TestingCore
  TestingRendering)
if (PEELAWAY_WRAP_PYTHON)
  list(APPEND peelaway_vtk_components Python WrappingPythonCore)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${peelaway_vtk_components})
find_package(glm REQUIRED)

# VTK 9.1 needs this for implementable modules (OpenGL rendering factories).
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Baselines are plain PNG files in the source tree.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(PEELAWAY_TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${PEELAWAY_TEST_OUTPUT_DIRECTORY}")

set(peelaway_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/PeelAway")
if (PEELAWAY_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  vtk_module_python_default_destination(peelaway_python_destination)
  # The interpreter that tests and examples use must be the one VTK's Python
  # modules were built for (Debian: /usr/bin/python3), not whichever comes
  # first on PATH.
  set(PEELAWAY_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH
    "Python interpreter that has VTK's vtkmodules")
endif ()

if (PEELAWAY_WRAP_PYTHON)
  # vtk_add_test_python() runs this instead of vtkpython (Debian has none).
  set(_vtk_testing_python_exe "${PEELAWAY_PYTHON_EXECUTABLE}")
  set(_vtk_test_python_args
    "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Python/peelaway_test_driver.py"
    --package-path "${CMAKE_BINARY_DIR}/${peelaway_python_destination}")
endif ()

# The three library modules only: Module/ParaView has a module of its own
# for ParaView's VTK, which this build must not see.
set(peelaway_module_files "")
foreach (peelaway_module_dir IN ITEMS Filters Rendering Interaction)
  list(APPEND peelaway_module_files "${CMAKE_CURRENT_SOURCE_DIR}/${peelaway_module_dir}/vtk.module")
endforeach ()
# Header-only helpers that the modules' C++ tests and the benchmarks share.
if (BUILD_TESTING OR PEELAWAY_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Cxx)
endif ()
vtk_module_scan(
  MODULE_FILES        ${peelaway_module_files}
  REQUEST_MODULES     PeelAway::Filters PeelAway::Rendering PeelAway::Interaction
  PROVIDES_MODULES    peelaway_modules
  ENABLE_TESTS        "${BUILD_TESTING}")

vtk_module_build(
  MODULES             ${peelaway_modules}
  INSTALL_EXPORT      PeelAway
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PeelAway"
  CMAKE_DESTINATION   "${peelaway_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/PeelAway"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/PeelAway"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "1"
  TEST_DIRECTORY_NAME "Testing"
  TEST_DATA_TARGET    PeelAwayData
  TEST_OUTPUT_DIRECTORY "${PEELAWAY_TEST_OUTPUT_DIRECTORY}")

if (PEELAWAY_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${peelaway_modules}
    TARGET              PeelAway::Python
    WRAPPED_MODULES     peelaway_wrapped_modules
    INSTALL_EXPORT      PeelAwayPython
    PYTHON_PACKAGE      "peelaway"
    MODULE_DESTINATION  "${peelaway_python_destination}"
    CMAKE_DESTINATION   "${peelaway_cmake_destination}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  add_subdirectory(Module/Python)
endif ()

if (BUILD_TESTING)
  ExternalData_add_target(PeelAwayData)
endif ()

if (PEELAWAY_BUILD_EXAMPLES)
  # The standalone find_package(PeelAway) project, here on the build tree's
  # targets (PeelAway-InstallTree builds it on the install tree).
  add_subdirectory(Examples/Cxx)
endif ()

if (PEELAWAY_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Benchmarks)
endif ()

if (PEELAWAY_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()
add_subdirectory(Testing/ApiFuzz)

include(CMakePackageConfigHelpers)
string(REPLACE ";" " " PEELAWAY_VTK_RUNTIME_COMPONENTS "${peelaway_vtk_runtime_components}")
configure_package_config_file(CMake/PeelAwayConfig.cmake.in
  "${CMAKE_BINARY_DIR}/PeelAwayConfig.cmake"
  INSTALL_DESTINATION "${peelaway_cmake_destination}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/PeelAwayConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/PeelAwayConfig.cmake"
  "${CMAKE_BINARY_DIR}/PeelAwayConfigVersion.cmake"
  DESTINATION "${peelaway_cmake_destination}")

if (BUILD_TESTING)
  # The install tree works for a downstream find_package(PeelAway) project.
  add_test(NAME PeelAway-InstallTree
    COMMAND "${CMAKE_COMMAND}"
      "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
      "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/InstallTree"
      "-DPYTHON=${PEELAWAY_PYTHON_EXECUTABLE}"
      "-DVTK_DIR=${VTK_DIR}"
      "-DWRAP_PYTHON=${PEELAWAY_WRAP_PYTHON}"
      -P "${CMAKE_SOURCE_DIR}/Testing/InstallTree.cmake")
  set_tests_properties(PeelAway-InstallTree PROPERTIES TIMEOUT 600)
  if (PEELAWAY_WRAP_PYTHON)
    # The README's main job: the Python example renders a peeled phantom.
    add_test(NAME PeelAway-ExampleRenderPeel
      COMMAND "${CMAKE_COMMAND}" -E env
        "PYTHONPATH=${CMAKE_BINARY_DIR}/${peelaway_python_destination}"
        "${PEELAWAY_PYTHON_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/RenderPeel.py"
        --dimensions 64 --size 200 200
        --output "${PEELAWAY_TEST_OUTPUT_DIRECTORY}/ExampleRenderPeel.png")
    set_tests_properties(PeelAway-ExampleRenderPeel PROPERTIES
      PASS_REGULAR_EXPRESSION "wrote .*ExampleRenderPeel.png"
      FAIL_REGULAR_EXPRESSION "warning|error|Error")
    # Missing, foreign, truncated and damaged files given to the example.
    add_test(NAME PeelAway-ExampleRenderPeelBadInput
      COMMAND "${CMAKE_COMMAND}" -E env
        "PYTHONPATH=${CMAKE_BINARY_DIR}/${peelaway_python_destination}"
        "PEELAWAY_PYTHON=${PEELAWAY_PYTHON_EXECUTABLE}"
        "${PEELAWAY_PYTHON_EXECUTABLE}"
        "${CMAKE_SOURCE_DIR}/Examples/Testing/TestRenderPeelBadInput.py"
        "${CMAKE_SOURCE_DIR}/Examples/Python/RenderPeel.py"
        "${PEELAWAY_TEST_OUTPUT_DIRECTORY}/RenderPeelBadInput")
    set_tests_properties(PeelAway-ExampleRenderPeelBadInput PROPERTIES TIMEOUT 300)
    # NIfTI files with turned, mirrored and oblique sforms, placed as the
    # examples place them: the same world object as a direction matrix.
    add_test(NAME PeelAway-ExampleScannerSpace
      COMMAND "${CMAKE_COMMAND}" -E env
        "PYTHONPATH=${CMAKE_BINARY_DIR}/${peelaway_python_destination}"
        "${PEELAWAY_PYTHON_EXECUTABLE}"
        "${CMAKE_SOURCE_DIR}/Examples/Testing/TestExampleScannerSpace.py"
        "${CMAKE_SOURCE_DIR}/Examples/Python"
        "${PEELAWAY_TEST_OUTPUT_DIRECTORY}/ExampleScannerSpace")
    # The automatic peel of an atlas region of Colin27 (mricron-data).
    add_test(NAME PeelAway-ExampleRenderFeaturePeel
      COMMAND "${CMAKE_COMMAND}" -E env
        "PYTHONPATH=${CMAKE_BINARY_DIR}/${peelaway_python_destination}"
        "PEELAWAY_PYTHON=${PEELAWAY_PYTHON_EXECUTABLE}"
        "${PEELAWAY_PYTHON_EXECUTABLE}"
        "${CMAKE_SOURCE_DIR}/Examples/Testing/TestRenderFeaturePeel.py"
        "${CMAKE_SOURCE_DIR}/Examples/Python/RenderFeaturePeel.py"
        "${PEELAWAY_TEST_OUTPUT_DIRECTORY}/RenderFeaturePeel")
    set_tests_properties(PeelAway-ExampleRenderFeaturePeel PROPERTIES TIMEOUT 600)
    # The example under valgrind's memcheck: nothing that starts in PeelAway.
    find_program(PEELAWAY_VALGRIND valgrind)
    if (PEELAWAY_VALGRIND)
      add_test(NAME PeelAway-ExampleRenderPeelValgrind
        COMMAND "${CMAKE_COMMAND}" -E env
          "PYTHONPATH=${CMAKE_BINARY_DIR}/${peelaway_python_destination}"
          "PEELAWAY_PYTHON=${PEELAWAY_PYTHON_EXECUTABLE}"
          "${PEELAWAY_PYTHON_EXECUTABLE}"
          "${CMAKE_SOURCE_DIR}/Examples/Testing/TestRenderPeelValgrind.py"
          "${CMAKE_SOURCE_DIR}/Examples/Python/RenderPeel.py"
          "${PEELAWAY_TEST_OUTPUT_DIRECTORY}/RenderPeelValgrind")
      set_tests_properties(PeelAway-ExampleRenderPeelValgrind PROPERTIES TIMEOUT 1500)
    endif ()
  endif ()
endif ()
