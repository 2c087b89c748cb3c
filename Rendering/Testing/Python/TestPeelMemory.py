"""A long animation keeps memory flat: 1,000 frames of a peel
opening and closing while the camera orbits (so the view-dependent peel is
re-oriented and its template regenerated and uploaded every frame). The
resident set size after the first 200 frames (textures, shaders and
Mesa's caches in place) and after all 1,000 must agree within 8 MiB
(docs/ACCURACY.md has the measured growth): a leak of one template (64^3
RGBA32F, 4 MiB) every 400 frames would exceed it."""

import math
import os
import sys

import peelaway

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "Testing", "Python"))
from peel_test_scene import peel_pipeline  # noqa: E402 (after the path)

FRAMES = 1000
WARM_UP = 200
BOUND_MIB = 8.0


def resident_mib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    raise SystemExit("error: no VmRSS in /proc/self/status")


def main():
    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(32, 32, 32)
    phantom.Update()
    centre, axes = [0.0] * 3, [0.0] * 3
    phantom.GetOuterEllipsoid(centre, axes)
    peel = peelaway.vtkPeel()
    peel.SetSurfacePoint(centre[0], centre[1], centre[2] + axes[2])
    peel.SetNormal(0.0, 0.0, 1.0)
    peel.SetHalfExtents(0.6 * axes[0], 0.5 * axes[0], 0.6 * axes[0])
    peel.SetDepth(0.4 * axes[0])
    mapper, _, renderer, window = peel_pipeline(phantom, 64)
    mapper.SetPeel(peel)
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(1.0)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0], centre[1] - 100.0, centre[2] + 60.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCamera()

    uploads0 = mapper.GetNumberOfTemplateUploads()
    at_warm_up = None
    for frame in range(FRAMES):
        peel.SetAngle(90.0 + 80.0 * math.sin(frame * 0.05))
        camera.Azimuth(1.0)
        window.Render()
        if frame + 1 == WARM_UP:
            at_warm_up = resident_mib()
    at_end = resident_mib()
    uploads = mapper.GetNumberOfTemplateUploads() - uploads0
    growth = at_end - at_warm_up
    print(f"resident set after {WARM_UP} frames {at_warm_up:.1f} MiB, after {FRAMES} "
          f"{at_end:.1f} MiB: growth {growth:.1f} MiB (bound {BOUND_MIB}); "
          f"{uploads} template uploads, {mapper.GetNumberOfShaderBuilds()} shader builds")
    failures = 0
    if uploads < FRAMES - 1:
        print("FAILED: the template was not regenerated and uploaded every frame")
        failures += 1
    if mapper.GetNumberOfShaderBuilds() != 1:
        print("FAILED: the animation rebuilt the shader")
        failures += 1
    if not growth <= BOUND_MIB:
        print("FAILED: memory grows during the animation")
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
