"""RenderFeaturePeel.py: the automatic peel of an atlas region of
Colin27 by name and by number writes an image in which the region shows
(green pixels); bad requests give one line naming the problem, a non-zero
exit status and no image: an unknown name, a label with no voxel, an atlas
on another grid, a missing atlas.

    TestRenderFeaturePeel.py <RenderFeaturePeel.py> <scratch folder>

Needs Debian's mricron-data (/usr/share/mricron/templates).
"""

import os
import subprocess
import sys

import peelaway  # noqa: F401 (VTK's rendering modules, as the example)
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkNIFTIImageWriter, vtkPNGReader

# The interpreter that has VTK, as the build chose it: under ParaView's
# pvpython, sys.executable does not name pvpython.
PYTHON = os.environ.get("PEELAWAY_PYTHON") or sys.executable

TEMPLATES = "/usr/share/mricron/templates"


def run(example, *args):
    result = subprocess.run([PYTHON, example, "--size", "160", "160", *args],
                            capture_output=True, text=True, timeout=240)
    return result.returncode, result.stdout + result.stderr


def green_pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    n = scalars.GetNumberOfComponents()
    count = 0
    for i in range(scalars.GetNumberOfTuples()):
        r, g, b = (scalars.GetComponent(i, c) for c in range(3))
        count += g - max(r, b) >= 100
    return count


def main(example, scratch):
    if not os.path.isfile(os.path.join(TEMPLATES, "aal.nii.gz")):
        print(f"FAILED: {TEMPLATES} lacks the atlas (install Debian's mricron-data)")
        return 1
    os.makedirs(scratch, exist_ok=True)
    failures = 0

    for label in ("Thalamus_L", "37"):
        output = os.path.join(scratch, f"feature-{label}.png")
        if os.path.exists(output):
            os.remove(output)
        code, text = run(example, "--label", label, "--output", output)
        ok = code == 0 and os.path.isfile(output) and "placed in" in text
        green = green_pixels(output) if ok else 0
        print(f"label {label}: exit {code}, {green} green pixels")
        if not ok or green < 50 or "Traceback" in text:
            print(f"FAILED: label {label}:\n{text}")
            failures += 1

    small = os.path.join(scratch, "small.nii")
    image = vtkImageData()
    image.SetDimensions(20, 20, 20)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    image.GetPointData().GetScalars().Fill(1)
    writer = vtkNIFTIImageWriter()
    writer.SetInputData(image)
    writer.SetFileName(small)
    writer.Write()
    cases = [
        (["--label", "No_Such_Region"], "unknown label"),
        (["--label", "999"], "no voxel of label 999"),
        (["--atlas", small, "--label", "1"], "another grid"),
        (["--atlas", os.path.join(scratch, "missing.nii.gz")], "not found"),
    ]
    for args, expected in cases:
        output = os.path.join(scratch, "bad.png")
        if os.path.exists(output):
            os.remove(output)
        code, text = run(example, *args, "--output", output)
        lines = [line for line in text.strip().splitlines() if line.strip()]
        print(f"{' '.join(args)}: exit {code}: {lines[-1] if lines else ''}")
        if code == 0 or expected not in text or "Traceback" in text or os.path.exists(output):
            print(f"FAILED: expected a clean error naming {expected!r}:\n{text}")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
