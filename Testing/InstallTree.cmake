# Installs the build into a fresh prefix and builds Examples/Cxx against it
# with find_package(PeelAway), then runs it; also imports the installed
# Python package (where the build wraps it). Run by ctest as `cmake -P` with
# BUILD_DIR, SOURCE_DIR, WORK_DIR, PYTHON, VTK_DIR (the VTK the build used,
# which the downstream project must find too) and WRAP_PYTHON set.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif ()
  message(STATUS "${out}")
endfunction()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/Cxx" -B "${WORK_DIR}/example"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DVTK_DIR=${VTK_DIR}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/example" -j 2)
run("${WORK_DIR}/example/PeelTemplateInfo" 90)
# The C++ viewer, offscreen (ctest runs under Xvfb).
run("${WORK_DIR}/example/PeelViewer" --offscreen --dimensions 48 --size 160 160
  --output "${WORK_DIR}/PeelViewer.png")
if (NOT EXISTS "${WORK_DIR}/PeelViewer.png")
  message(FATAL_ERROR "PeelViewer wrote no image")
endif ()

if (NOT WRAP_PYTHON)
  return()
endif ()
file(GLOB_RECURSE init "${prefix}/__init__.py")
list(FILTER init INCLUDE REGEX "/peelaway/__init__\\.py$")
if (NOT init)
  message(FATAL_ERROR "the installed tree has no peelaway package")
endif ()
list(GET init 0 init)
get_filename_component(package_dir "${init}" DIRECTORY)
get_filename_component(site_dir "${package_dir}" DIRECTORY)
run("${CMAKE_COMMAND}" -E env "PYTHONPATH=${site_dir}" "${PYTHON}" -c
  "import peelaway, sys; t = peelaway.vtkPeelTemplateSource(); t.Update(); assert t.GetOutput().GetNumberOfPoints() == 64**3; assert '${prefix}' in peelaway.__file__")
