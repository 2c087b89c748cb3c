# The plugin's tests, run with `ctest --test-dir <this build>`, in order:
#   PeelAwayPlugin-Reference  the phantom, template and deformed phantom from
#                             PeelAway's VTK build (Debian's VTK 9.1), as .vti
#   PeelAwayPlugin-pvpython   the plugin in pvpython equals them
#   PeelAwayPlugin-MPI        2 ranks of pvbatch equal them piece by piece and
#                             render the baseline image
#   PeelAwayPlugin-Representation-pvpython, -pvbatch, -MPI, -pvserver
#                             the Peel Volume representation draws the GPU
#                             peel (the baseline image); on 2 ranks it says
#                             why it does not
#   PeelAwayPlugin-RepresentationDirection  an image with a direction matrix
#                             draws as the axis-aligned one placed by
#                             Orientation and Position
#   PeelAwayPlugin-GUI        the paraview GUI shows the Peel's box widget
#   PeelAwayPlugin-RepresentationGUI  the GUI draws the Peel Volume
#                             representation and its Peel's box widget
# The reference needs the VTK build's peelaway package: PEELAWAY_PYTHONPATH.
get_filename_component(peelaway_root "${CMAKE_CURRENT_SOURCE_DIR}/../../../.." ABSOLUTE)
set(PEELAWAY_PYTHONPATH "${peelaway_root}/build/lib/python3/dist-packages" CACHE PATH
  "The site-packages folder of PeelAway's VTK build (has the peelaway package)")
set(PEELAWAY_REFERENCE_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Python interpreter that has the VTK build's vtkmodules (Debian: /usr/bin/python3)")
find_program(PEELAWAY_MPIEXEC NAMES mpiexec)
find_program(PEELAWAY_XVFB_RUN NAMES xvfb-run)
foreach (program IN ITEMS pvpython pvbatch pvserver paraview)
  set(peelaway_${program} "${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_BINDIR}/${program}")
  if (NOT EXISTS "${peelaway_${program}}")
    message(FATAL_ERROR "The plugin's tests need ${peelaway_${program}}.")
  endif ()
endforeach ()
if (NOT PEELAWAY_MPIEXEC OR NOT PEELAWAY_XVFB_RUN)
  message(FATAL_ERROR "The plugin's tests need mpiexec (openmpi-bin) and xvfb-run (xvfb).")
endif ()

set(tests "${CMAKE_CURRENT_SOURCE_DIR}")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(plugin "$<TARGET_FILE:PeelAway>")
set(driver "${CMAKE_CURRENT_SOURCE_DIR}/peelaway_xvfb_test.sh")

add_test(NAME PeelAwayPlugin-Reference
  COMMAND "${PEELAWAY_REFERENCE_PYTHON}" "${tests}/peelaway_reference.py" "${out}/reference")
set_tests_properties(PeelAwayPlugin-Reference PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PEELAWAY_PYTHONPATH}:${tests}"
  FIXTURES_SETUP PeelAwayPluginReference)

add_test(NAME PeelAwayPlugin-pvpython
  COMMAND "${peelaway_pvpython}" "${tests}/TestPeelAwayPlugin.py" "${plugin}" "${out}/reference")
set_tests_properties(PeelAwayPlugin-pvpython PROPERTIES
  ENVIRONMENT "PYTHONPATH=${tests}"
  FIXTURES_REQUIRED PeelAwayPluginReference)

# A rank that cannot open the display (seen once in CI: "bad X server
# connection" from a fresh Xvfb) says nothing about the plugin: that one
# failure is run again, once, on a new server. Each run has 300 s. The
# exit status of mpiexec is not the verdict: the last line is. OpenMPI's
# root variables stand for --allow-run-as-root (CI runs as root).
add_test(NAME PeelAwayPlugin-MPI
  COMMAND "${driver}" --log "${out}/mpi.log" --pass "TestPeelAwayPluginMPI: passed"
    --timeout 300 --retry-on "bad X server connection" --ignore-status --
    "${PEELAWAY_MPIEXEC}" --oversubscribe -n 2 "${peelaway_pvbatch}"
    "${tests}/TestPeelAwayPluginMPI.py" "${plugin}" "${out}/reference" "${out}"
    "${tests}/Data/Baseline/TestPeelAwayPluginMPI.png")
set_tests_properties(PeelAwayPlugin-MPI PROPERTIES
  ENVIRONMENT "PYTHONPATH=${tests};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  FIXTURES_REQUIRED PeelAwayPluginReference
  TIMEOUT 660)

# The Peel Volume representation (vtkPeelVolumeRepresentation), each run on
# an Xvfb of its own (TestPeelVolumeRepresentation.py; images in
# representation-*/): in pvpython, in pvbatch and in pvpython connected to
# a pvserver on loopback (the data and the peel on the server), angle 0
# draws the plain volume and an open peel the baseline image; on 2 ranks of
# pvbatch it says once that it draws without the peel, and does.
set(representation_baseline "${tests}/Data/Baseline/TestPeelVolumeRepresentation.png")
foreach (runner IN ITEMS pvpython pvbatch MPI pvserver)
  if (runner STREQUAL "MPI")
    set(command "${PEELAWAY_MPIEXEC}" --oversubscribe -n 2 "${peelaway_pvbatch}")
  elseif (runner STREQUAL "pvserver")
    set(command "${tests}/peelaway_client_server.sh" "${peelaway_pvserver}"
      "${out}/pvserver.log" -- "${peelaway_pvpython}")
  else ()
    set(command "${peelaway_${runner}}")
  endif ()
  add_test(NAME PeelAwayPlugin-Representation-${runner}
    COMMAND "${driver}" --log "${out}/representation-${runner}.log"
      --pass "TestPeelVolumeRepresentation: passed" --timeout 300
      --retry-on "bad X server connection" --ignore-status --
      ${command} "${tests}/TestPeelVolumeRepresentation.py" "${plugin}"
      "${out}/representation-${runner}" "${representation_baseline}")
  # (the pvserver runner appends the server's address)
  set_tests_properties(PeelAwayPlugin-Representation-${runner} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${tests};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    TIMEOUT 660)
endforeach ()

# An image with a direction matrix under the Peel Volume representation:
# the same world object as the axis-aligned image placed by the
# representation's Orientation and Position (images in direction/).
add_test(NAME PeelAwayPlugin-RepresentationDirection
  COMMAND "${driver}" --log "${out}/direction.log"
    --pass "TestPeelVolumeRepresentationDirection: passed" --timeout 300
    --retry-on "bad X server connection" --ignore-status --
    "${peelaway_pvpython}" "${tests}/TestPeelVolumeRepresentationDirection.py" "${plugin}"
    "${out}/direction")
set_tests_properties(PeelAwayPlugin-RepresentationDirection PROPERTIES
  ENVIRONMENT "PYTHONPATH=${tests}" TIMEOUT 660)

# The GUI loads the plugin and shows the Peel's box widget for the active
# Peel Deform (TestPeelAwayPluginGUI.py; screen captures in gui/). Its
# settings go to gui/config, not to ~/.config.
add_test(NAME PeelAwayPlugin-GUI
  COMMAND "${driver}" --log "${out}/gui.log" --pass "TestPeelAwayPluginGUI: passed"
    --clean "${out}/gui" --
    timeout -k 10 120 "${peelaway_paraview}" --dr --data-directory=${tests}
    --script=${tests}/TestPeelAwayPluginGUI.py --test-script=${tests}/TestPeelAwayPluginGUI.xml
    --exit)
set_tests_properties(PeelAwayPlugin-GUI PROPERTIES
  ENVIRONMENT "PYTHONPATH=${tests};PEELAWAY_PLUGIN=${plugin};PEELAWAY_GUI_OUTPUT=${out}/gui;XDG_CONFIG_HOME=${out}/gui/config"
  TIMEOUT 300)

# The GUI draws the Peel Volume representation and shows its Peel's box
# widget (TestPeelVolumeRepresentationGUI.py; screen captures in
# gui-representation/).
add_test(NAME PeelAwayPlugin-RepresentationGUI
  COMMAND "${driver}" --log "${out}/gui-representation.log"
    --pass "TestPeelVolumeRepresentationGUI: passed" --clean "${out}/gui-representation" --
    timeout -k 10 120 "${peelaway_paraview}" --dr --data-directory=${tests}
    --script=${tests}/TestPeelVolumeRepresentationGUI.py
    --test-script=${tests}/TestPeelVolumeRepresentationGUI.xml --exit)
set_tests_properties(PeelAwayPlugin-RepresentationGUI PROPERTIES
  ENVIRONMENT "PYTHONPATH=${tests};PEELAWAY_PLUGIN=${plugin};PEELAWAY_GUI_OUTPUT=${out}/gui-representation;XDG_CONFIG_HOME=${out}/gui-representation/config"
  TIMEOUT 300)
