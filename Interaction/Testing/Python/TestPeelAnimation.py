"""The peel's opening animation (vtkPeelRepresentation, docs/DESIGN.md §4.1).

A vtkPeelRepresentation and a vtkVolume whose vtkPeelVolumeMapper draws the
representation's peel render offscreen. With the angle set to 120 degrees,
StartAnimation(0) and AdvanceAnimation(t) on a fake clock t = 0, 0.1, ...,
1.0 (AnimationDuration 1), one render per step, must:

  - open the peel from exactly 0 to exactly 120 degrees, strictly rising
    every frame, AdvanceAnimation returning true until the last frame and
    GetAnimating() turning false there (and staying so);
  - regenerate the template every frame for the frame's angle (the source's
    and the template's MTime rise, and the template's displacement and
    regions equal the rigid peel of docs/DESIGN.md §3.2.1 at that angle);
  - upload the template once per frame (GetNumberOfTemplateUploads grows by
    exactly one) and never rebuild the shader after the first frame;
  - visibly open the surface (the first and last images differ).

It prints the median time of peel.GetTemplate() right after the angle change
(the per-frame regeneration of the default 64^3 template, which an
animation pays every frame; docs/PERFORMANCE.md has the measured times).
"""

import math
import os
import statistics
import sys
import time

import numpy as np
from vtkmodules.test import Testing
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

import peelaway

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "Testing", "Python"))
from peel_test_scene import peel_pipeline  # noqa: E402 (after the path)
TARGET = 120.0


def grab(window):
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    return vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars()).astype(float)


def rigid_peel(resolution, degrees):
    """docs/DESIGN.md §3.2.1 / vtkPeelMath.h in numpy (double, as the source
    computes): D = R^-1 u - u and the region A, x fastest."""
    nx, ny, nz = resolution
    axis = [-1.0 + (2.0 * np.arange(n)) / (n - 1) for n in resolution]
    z, y, x = np.meshgrid(axis[2], axis[1], axis[0], indexing="ij")
    quarter = degrees / 90.0
    if quarter == round(quarter):
        k = int(round(quarter)) % 4
        c, s = (1.0, 0.0, -1.0, 0.0)[k], (0.0, 1.0, 0.0, -1.0)[k]
    else:
        radians = degrees * (3.14159265358979323846 / 180.0)
        c, s = math.cos(radians), math.sin(radians)
    sx, sy, sz = x * c + z * s, y, -x * s + z * c

    def in_flap(a, b, d):
        return (np.abs(a) <= 1) & (np.abs(b) <= 1) & (np.abs(d) <= 1) & (a > 0) & (d > 0)

    src, dst = in_flap(sx, sy, sz), in_flap(x, y, z)
    region = np.where(src, np.where(dst, 1, 3), np.where(dst, 2, 0))
    d = np.stack([sx - x, sy - y, sz - z], axis=-1).reshape(-1, 3)
    return d, region.reshape(-1)


class TestPeelAnimation(Testing.vtkTest):
    def testOpening(self):
        phantom = peelaway.vtkPeelPhantomSource()
        phantom.SetDimensions(32, 32, 32)
        phantom.Update()
        center, axes = [0.0] * 3, [0.0] * 3
        phantom.GetOuterEllipsoid(center, axes)

        rep = peelaway.vtkPeelRepresentation()
        peel = rep.GetPeel()
        peel.SetSurfacePoint(center[0], center[1], center[2] + axes[2])
        peel.SetNormal(0, 0, 1)
        peel.SetHalfExtents(8, 7, 8)
        peel.SetDepth(5)
        self.assertEqual(tuple(peel.GetTemplateResolution()), (64, 64, 64),
                         "the default template is 64^3")

        mapper, volume, renderer, window = peel_pipeline(phantom, 96)
        mapper.SetPeel(rep.GetPeel())
        self.assertTrue(mapper.GetPeel() is peel, "the mapper draws the representation's peel")
        rep.SetRenderer(renderer)
        rep.SetVolume(volume)
        renderer.AddViewProp(rep)
        camera = renderer.GetActiveCamera()
        camera.SetFocalPoint(center)
        camera.SetPosition(center[0], center[1] - 60, center[2] + 60)
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCamera()

        rep.SetAnimationDuration(1.0)
        self.assertEqual(rep.GetAnimationDuration(), 1.0)
        peel.SetAngle(TARGET)
        self.assertEqual(peel.GetAngle(), TARGET)
        self.assertFalse(rep.GetAnimating())
        rep.StartAnimation(0.0)
        self.assertTrue(rep.GetAnimating(), "StartAnimation starts an animation")
        self.assertEqual(peel.GetAngle(), 0.0, "the opening starts closed")

        source = peel.GetTemplateSource()
        failures = []
        angles, running, uploads, builds, source_times, template_times = [], [], [], [], [], []
        regen = []
        first = last = None
        frames = 11
        for k in range(frames):
            t = k / 10.0  # the fake clock: exactly 0, 0.1, ..., 1.0
            running.append(rep.AdvanceAnimation(t))
            angles.append(peel.GetAngle())
            source_times.append(source.GetMTime())
            start = time.perf_counter()
            image = peel.GetTemplate()
            elapsed = time.perf_counter() - start
            template_times.append(image.GetMTime())
            if k > 0:
                regen.append(elapsed)
            # The template is the rigid peel at this frame's angle.
            values = vtk_to_numpy(image.GetPointData().GetScalars())
            res = image.GetDimensions()
            if tuple(res) != (64, 64, 64):
                failures.append("frame %d: template is %s, not 64^3" % (k, res))
            d, region = rigid_peel(res, angles[-1])
            err = float(np.max(np.abs(values[:, :3] - d)))
            mismatched = int(np.count_nonzero(values[:, 3] != region))
            if err > 1e-6 or mismatched:
                failures.append("frame %d (angle %.6g): template does not match the angle"
                                " (max |D - D_ref| %.3g, %d regions differ)"
                                % (k, angles[-1], err, mismatched))
            window.Render()
            uploads.append(mapper.GetNumberOfTemplateUploads())
            builds.append(mapper.GetNumberOfShaderBuilds())
            if k == 0:
                first = grab(window)
            elif k == frames - 1:
                last = grab(window)

        # After the end: nothing moves, nothing is uploaded again.
        after = rep.AdvanceAnimation(1.5)
        self.assertFalse(after, "AdvanceAnimation after the end returns false")
        after_angle = peel.GetAngle()
        window.Render()
        uploads_after = mapper.GetNumberOfTemplateUploads()

        changed = float((np.abs(last - first).max(axis=1) > 8).mean())
        median_ms = 1000.0 * statistics.median(regen)
        print("TestPeelAnimation: frames %d, fake clock 0..1 s in 0.1 s steps" % frames)
        print("  angles: " + ", ".join("%.6g" % a for a in angles))
        print("  AdvanceAnimation returned: %s; GetAnimating at the end: %s"
              % (running, rep.GetAnimating()))
        print("  template source MTime: %s" % source_times)
        print("  template MTime:        %s" % template_times)
        print("  template uploads:      %s (after the end: %d)" % (uploads, uploads_after))
        print("  shader builds:         %s" % builds)
        print("  pixels changed first -> last frame: %.1f%%" % (100.0 * changed))
        print("  template regeneration 64^3 per frame: median %.2f ms (min %.2f, max %.2f,"
              " %d frames)" % (median_ms, 1000 * min(regen), 1000 * max(regen), len(regen)))

        # The angle: exactly 0 first, strictly rising, exactly TARGET last.
        if angles[0] != 0.0:
            failures.append("first frame angle %r, expected 0" % angles[0])
        for k in range(1, frames):
            if not angles[k] > angles[k - 1]:
                failures.append("angle did not rise at frame %d: %r -> %r"
                                % (k, angles[k - 1], angles[k]))
        if angles[-1] != TARGET:
            failures.append("last angle %r, expected exactly %r" % (angles[-1], TARGET))
        if any(not (0.0 <= a <= TARGET) for a in angles):
            failures.append("angle outside [0, %g]: %s" % (TARGET, angles))
        if running[:-1] != [True] * (frames - 1) or running[-1] is not False:
            failures.append("AdvanceAnimation returned %s; expected true until the last frame"
                            % running)
        if rep.GetAnimating():
            failures.append("GetAnimating() is still true after the last frame")
        if after_angle != TARGET:
            failures.append("the angle moved after the end: %r" % after_angle)
        # Regenerated every frame (frame 0 keeps StartAnimation's angle 0).
        for k in range(1, frames):
            if not source_times[k] > source_times[k - 1]:
                failures.append("frame %d: the template source's MTime did not rise" % k)
            if not template_times[k] > template_times[k - 1]:
                failures.append("frame %d: the template was not regenerated (MTime %d -> %d)"
                                % (k, template_times[k - 1], template_times[k]))
        # One upload per frame, no shader rebuild after the first frame.
        if uploads[0] < 1:
            failures.append("no template upload in the first frame")
        for k in range(1, frames):
            if uploads[k] - uploads[k - 1] != 1:
                failures.append("frame %d: %d template uploads (expected exactly 1)"
                                % (k, uploads[k] - uploads[k - 1]))
            if builds[k] != builds[0]:
                failures.append("frame %d: the shader was rebuilt (%d -> %d builds)"
                                % (k, builds[0], builds[k]))
        if builds[0] < 1:
            failures.append("the first frame built no shader (%d): is the peel rendered?"
                            % builds[0])
        if uploads_after != uploads[-1]:
            failures.append("a render without an angle change uploaded the template again"
                            " (%d -> %d)" % (uploads[-1], uploads_after))
        if not changed > 0.01:
            failures.append("the opened peel does not change the image (%.2f%% of pixels)"
                            % (100.0 * changed))

        # A second opening: StartAnimation again targets the current (120)
        # angle; half-way through the duration gives a strictly intermediate angle.
        rep.StartAnimation(2.0)
        restart = (rep.GetAnimating(), peel.GetAngle())
        rep.AdvanceAnimation(2.5)
        half = peel.GetAngle()
        rep.AdvanceAnimation(3.0)
        end = (rep.GetAnimating(), peel.GetAngle())
        print("  second opening: start %s, t=+0.5 angle %.6g, end %s" % (restart, half, end))
        if restart != (True, 0.0) or not (0.0 < half < TARGET) or end != (False, TARGET):
            failures.append("second opening: start %s, half-way %r, end %s"
                            % (restart, half, end))

        for f in failures:
            print("  FAIL " + f)
        self.assertEqual(failures, [])


    def testSelectionDuringOpening(self):
        """The opening stays with the peel it started on when another peel
        is selected meanwhile (a click on another box selects it through
        SetPeel); starting it on the other peel opens the first fully."""
        rep = peelaway.vtkPeelRepresentation()
        first = rep.GetPeel()
        first.SetAngle(120.0)
        second = peelaway.vtkPeel()
        second.SetAngle(45.0)
        rep.SetAnimationDuration(1.0)

        rep.StartAnimation(0.0)
        self.assertTrue(rep.AdvanceAnimation(0.5))
        self.assertEqual(first.GetAngle(), 60.0)
        rep.SetPeel(second)
        self.assertTrue(rep.AdvanceAnimation(0.75), "the opening goes on")
        self.assertEqual(first.GetAngle(), 90.0, "the first peel still opens")
        self.assertEqual(second.GetAngle(), 45.0, "the selected peel keeps its angle")
        self.assertFalse(rep.AdvanceAnimation(1.0))
        self.assertEqual(first.GetAngle(), 120.0, "the first peel opened fully")
        self.assertEqual(second.GetAngle(), 45.0)

        rep.SetPeel(first)
        rep.StartAnimation(2.0)
        self.assertTrue(rep.AdvanceAnimation(2.5))
        self.assertEqual(first.GetAngle(), 60.0)
        rep.SetPeel(second)
        rep.StartAnimation(2.5)
        self.assertEqual(first.GetAngle(), 120.0, "starting another opening finishes this one")
        self.assertEqual(second.GetAngle(), 0.0, "the second peel starts closed")
        self.assertTrue(rep.AdvanceAnimation(3.0))
        self.assertEqual(second.GetAngle(), 22.5)
        self.assertEqual(first.GetAngle(), 120.0)
        self.assertFalse(rep.AdvanceAnimation(3.5))
        self.assertEqual(second.GetAngle(), 45.0)
        print("TestPeelAnimation: selection during an opening: the first peel 60 -> 90 -> 120"
              " degrees while the second kept 45; then the second 0 -> 22.5 -> 45")


if __name__ == "__main__":
    Testing.main([(TestPeelAnimation, "test")])
