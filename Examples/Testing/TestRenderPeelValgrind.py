"""RenderPeel.py under valgrind's memcheck: no leak, invalid
access or use of uninitialised memory that starts in PeelAway's code.

    TestRenderPeelValgrind.py <RenderPeel.py> <scratch folder>

valgrind also reports what Python, VTK's wrapping and Mesa's llvmpipe do
(Python's type objects, VTK's wrapped classes registered at import, the
shader compiler's JIT): a report counts as PeelAway's when the innermost
frame outside the allocator and the C/C++ runtime is in a PeelAway library
(libPeelAway*, the peelaway Python module). The example renders a small
phantom so that memcheck finishes in a few minutes.
"""

import os
import re
import subprocess
import sys

# The interpreter that has VTK, as the build chose it: under ParaView's
# pvpython, sys.executable does not name pvpython.
PYTHON = os.environ.get("PEELAWAY_PYTHON") or sys.executable

RUNTIME = re.compile(r"vgpreload|/libc\.so|/libstdc\+\+|/libm\.so|ld-linux|\(dl-|"
                     r"malloc|calloc|realloc|operator new")
OURS = re.compile(r"libPeelAway|PeelAway.*\.so|vtkPeel")
KINDS = ("definitely lost", "Invalid read", "Invalid write", "Invalid free",
         "Conditional jump", "Use of uninitialised", "Uninitialised byte", "Syscall param",
         "Mismatched free", "Source and destination overlap")


def records(log):
    """valgrind's report blocks: runs of '==pid== ' lines between blank ones."""
    block = []
    for line in log.splitlines():
        text = re.sub(r"^==\d+== ?", "", line)
        if text.strip():
            block.append(text)
        elif block:
            yield block
            block = []
    if block:
        yield block


def ours(block):
    for frame in block[1:]:
        if not re.match(r"\s*(at|by) 0x", frame):
            continue
        if RUNTIME.search(frame):
            continue
        return bool(OURS.search(frame))
    return False


def main(example, scratch):
    os.makedirs(scratch, exist_ok=True)
    log_path = os.path.join(scratch, "memcheck.log")
    output = os.path.join(scratch, "valgrind.png")
    env = dict(os.environ, PYTHONMALLOC="malloc")
    run = subprocess.run(
        ["valgrind", "--leak-check=full", "--show-leak-kinds=definite", "--num-callers=40",
         f"--log-file={log_path}", PYTHON, example, "--dimensions", "32",
         "--size", "64", "64", "--output", output],
        env=env, capture_output=True, text=True, timeout=1500)
    if run.returncode != 0 or not os.path.exists(output):
        print(run.stdout, run.stderr)
        print(f"FAILED: the example under valgrind exited with {run.returncode}")
        return 1
    with open(log_path) as f:
        log = f.read()
    counted = {kind: 0 for kind in KINDS}
    found = []
    for block in records(log):
        kind = next((k for k in KINDS if k in block[0]), None)
        if kind is None:
            continue
        counted[kind] += 1
        if ours(block):
            found.append("\n".join(block[:12]))
    summary = re.findall(r"definitely lost: [\d,]+ bytes in [\d,]+ blocks", log)
    print(f"memcheck: {summary[-1] if summary else 'no leak summary'}; reports by kind "
          f"(all libraries): {counted}; PeelAway's: {len(found)}")
    for report in found:
        print("FAILED: a report that starts in PeelAway's code:\n" + report)
    return 1 if found else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
