"""Prints, one per line, the tests of the last ctest run in a build folder
that failed only because they could not open the X display.

Usage: display_failures.py BUILD_DIR

A test counts when it is in Testing/Temporary/LastTestsFailed.log and its
output in LastTest.log holds VTK's "bad X server connection" (a fresh Xvfb
refusing a client, which says nothing about PeelAway). Prints nothing when
some failed test is not such a failure, so that the caller reruns nothing
and the run fails as it is.
"""

import os
import re
import sys


def main():
    temporary = os.path.join(sys.argv[1], "Testing", "Temporary")
    try:
        with open(os.path.join(temporary, "LastTestsFailed.log")) as f:
            failed = [line.strip().split(":", 1)[1] for line in f if ":" in line]
        with open(os.path.join(temporary, "LastTest.log"), errors="replace") as f:
            log = f.read()
    except OSError:
        return 0
    display = []
    for name in failed:
        section = re.search(
            r"Testing: " + re.escape(name) + r"\n(.*?)\n\"" + re.escape(name) + r"\" end time",
            log, re.S)
        if not section or "bad X server connection" not in section.group(1):
            return 0
        display.append(name)
    for name in display:
        print(name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
