"""Runs a PeelAway Python test with VTK's own interpreter.

vtk_add_test_python() calls `<python> <args> --enable-bt <script> ...`, as it
would call vtkpython. Debian has no vtkpython, so CMake points it at
/usr/bin/python3 with this driver, which puts the build tree's package on
sys.path, drops the vtkpython-only flag and runs the script as __main__.
"""

import runpy
import sys


def main(argv):
    if len(argv) < 3 or argv[0] != "--package-path":
        sys.exit("usage: peelaway_test_driver.py --package-path DIR [--enable-bt] SCRIPT [ARGS]")
    sys.path.insert(0, argv[1])
    args = [a for a in argv[2:] if a != "--enable-bt"]
    sys.argv = args
    runpy.run_path(args[0], run_name="__main__")


if __name__ == "__main__":
    main(sys.argv[1:])
