"""RenderPeel.py on bad input files: each gives one line naming
the problem on stderr and a non-zero exit status, with no Python traceback
and no VTK error dump, and writes no image.

    TestRenderPeelBadInput.py <RenderPeel.py> <scratch folder>

The cases: a missing file, a file that is not NIfTI, a NIfTI file cut off
in its data (as a broken download), a .nii.gz whose compressed stream is
damaged, and a NIfTI volume with two components per voxel.
"""

import gzip
import os
import subprocess
import sys

import peelaway  # noqa: F401 (VTK's rendering modules, as the example)
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR
from vtkmodules.vtkIOImage import vtkNIFTIImageWriter

# The interpreter that has VTK, as the build chose it: under ParaView's
# pvpython, sys.executable does not name pvpython.
PYTHON = os.environ.get("PEELAWAY_PYTHON") or sys.executable


def write_nifti(path, components=1, size=24):
    image = vtkImageData()
    image.SetDimensions(size, size, size)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, components)
    scalars = image.GetPointData().GetScalars()
    for i in range(scalars.GetNumberOfValues()):
        scalars.SetValue(i, (i * 7) % 251)
    writer = vtkNIFTIImageWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


def main(example, scratch):
    os.makedirs(scratch, exist_ok=True)
    good = os.path.join(scratch, "good.nii")
    write_nifti(good)
    with open(good, "rb") as f:
        data = f.read()

    cases = {}
    # name -> (file, what the error line must say: one of these)
    cases["missing file"] = (os.path.join(scratch, "missing.nii.gz"), ("not found",))
    text = os.path.join(scratch, "notes.nii")
    with open(text, "w") as f:
        f.write("this is not a NIfTI volume\n" * 20)
    cases["not NIfTI"] = (text, ("not a NIfTI file",))
    truncated = os.path.join(scratch, "truncated.nii")
    with open(truncated, "wb") as f:
        f.write(data[: len(data) // 2])
    cases["truncated data"] = (truncated, ("could not read", "truncated"))
    damaged = os.path.join(scratch, "damaged.nii.gz")
    packed = bytearray(gzip.compress(data))
    for i in range(len(packed) // 2, len(packed) // 2 + 64):
        packed[i] ^= 0x5A
    with open(damaged, "wb") as f:
        f.write(bytes(packed))
    # Depending on where the damage falls, the header check or the read
    # fails.
    cases["damaged gzip stream"] = (damaged, ("could not read", "not a NIfTI file"))
    vectors = os.path.join(scratch, "vectors.nii")
    write_nifti(vectors, components=2)
    cases["two components"] = (vectors, ("2 components",))

    failures = 0
    for name, (path, expected) in cases.items():
        output = os.path.join(scratch, name.replace(" ", "_") + ".png")
        run = subprocess.run(
            [PYTHON, example, "--input", path, "--output", output, "--size", "64", "64"],
            capture_output=True, text=True, timeout=120)
        lines = [line for line in run.stderr.splitlines() if line.strip()]
        problems = []
        if run.returncode == 0:
            problems.append("exit status 0")
        if "Traceback" in run.stderr:
            problems.append("a Python traceback")
        if (len(lines) != 1 or not lines[0].startswith("error:")
                or not any(e in lines[0] for e in expected)):
            problems.append(f"stderr is not one 'error: ...' line saying one of {expected}")
        if os.path.exists(output):
            problems.append("an image was written")
        print(f"{name}: exit {run.returncode}, stderr {lines!r}")
        if problems:
            print(f"FAILED: {name}: {', '.join(problems)}")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
