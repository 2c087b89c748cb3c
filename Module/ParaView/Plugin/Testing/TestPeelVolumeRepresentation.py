"""The Peel Volume representation in pvpython or pvbatch: ParaView's volume
representation of image data drawn by vtkPeelVolumeMapper, with the peel on
its properties (Peel, PeelEnabled, ...). It is offered for image data; with
the peel closed (angle 0) it draws what it draws with the peel off, up to
rounding; opened, it changes the image where the peel is, follows the
view's camera, keeps a large flap in the frame when the camera is reset,
and matches the baseline image (needs an X display). On several ranks
(mpiexec -n 2 pvbatch) each rank holds a piece, which no flap can be drawn
from: the representation says so once and draws the volume without the
peel.

    pvpython TestPeelVolumeRepresentation.py <PeelAway.so> <output folder> <baseline PNG>
    [mpiexec -n 2] pvbatch TestPeelVolumeRepresentation.py <the same>
    pvpython TestPeelVolumeRepresentation.py <the same> <host:port of a pvserver>
"""

import os
import sys

import numpy
import paraview.simple as pvs
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkFileOutputWindow, vtkOutputWindow
import peelaway_plugin_scene as scene
from peelaway_plugin_helpers import png

SIZE = [300, 300]


def shot(view, output, name):
    path = os.path.join(output, name + ".png")
    pvs.Render(view)
    pvs.SaveScreenshot(path, view, ImageResolution=SIZE)
    return png(path).astype(float), path


def difference(a, b):
    """Largest channel difference and the fraction of pixels that differ."""
    delta = numpy.abs(a - b)
    return float(delta.max()), float((delta.max(axis=-1) > 0).mean())


def distributed(view, display, output, ranks):
    """Several ranks: one warning, and the image without the peel."""
    display.PeelEnabled = 0
    plain, _ = shot(view, output, "ranks-plain")
    display.PeelEnabled = 1
    opened, _ = shot(view, output, "ranks-peel")
    shot(view, output, "ranks-peel-again")
    vtkOutputWindow.SetInstance(None)
    with open(os.path.join(output, "messages.txt")) as f:
        text = f.read()
    said = text.count("draws the volume without the peel")
    most, fraction = difference(plain, opened)
    print(f"{ranks} ranks: said {said} time(s); the peel against the peel off: max {most:.0f}")
    failures = 0
    if said != 1:
        print(f"FAILED: on {ranks} ranks the representation says once why it does not peel")
        failures += 1
    if most != 0:
        print(f"FAILED: on {ranks} ranks the volume is drawn without the peel")
        failures += 1
    pvs.Delete(view)
    return failures


def main(plugin, output, baseline, server=None):
    os.makedirs(output, exist_ok=True)
    if server:
        # A client of a pvserver (host:port): the plugin on both sides; the
        # data and the GPU peel are the server's, the image comes back.
        host, port = server.rsplit(":", 1)
        pvs.Connect(host, int(port))
        pvs.LoadPlugin(plugin, remote=True, ns=globals())
    # The plugin's proxies are added to the namespace given (the module's).
    pvs.LoadPlugin(plugin, remote=False, ns=globals())
    failures = 0
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    if ranks > 1:
        # What this rank says, from its first render on.
        log = os.path.join(output, "messages.txt")
        if os.path.exists(log):
            os.remove(log)
        messages = vtkFileOutputWindow()
        messages.SetFileName(log)
        vtkOutputWindow.SetInstance(messages)

    def check(ok, what):
        nonlocal failures
        if not ok:
            print(f"FAILED: {what}")
            failures += 1

    phantom = globals()["PeelPhantom"](Dimensions=scene.DIMENSIONS)
    view = pvs.CreateRenderView()
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    display = pvs.Show(phantom, view)
    check("Peel Volume" in display.Representation.Available,
          "image data offers the Peel Volume representation")
    display.Representation = "Peel Volume"
    pvs.ColorBy(display, ("POINTS", "Density"))
    pvs.GetColorTransferFunction("Density").ApplyPreset("Cool to Warm", True)
    pvs.GetOpacityTransferFunction("Density").Points = [0, 0, 0.5, 0, 60, 0, 0.5, 0,
                                                         250, 0.8, 0.5, 0]
    display.Shade = 1
    for name, value in scene.PEEL.items():
        setattr(display.Peel, name, value)
    # After a first render, which resets the camera to the data.
    pvs.Render(view)
    view.CameraPosition = [48.0, -30.0, 62.0]
    view.CameraFocalPoint = [19.5, 17.5, 22.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]

    if ranks > 1:
        return failures + distributed(view, display, output, ranks)

    display.PeelEnabled = 0
    plain, _ = shot(view, output, "plain")
    display.PeelEnabled = 1
    display.Peel.Angle = 0.0
    closed, _ = shot(view, output, "closed")
    most, fraction = difference(plain, closed)
    print(f"angle 0 against the peel off: max {most:.0f}, {100 * fraction:.3f}% of the pixels")
    check(most <= 1 and fraction < 0.001, "angle 0: the image without the peel, up to rounding")

    display.Peel.Angle = scene.PEEL["Angle"]
    opened, path = shot(view, output, "TestPeelVolumeRepresentation")
    most, fraction = difference(plain, opened)
    print(f"open peel against the peel off: {100 * fraction:.1f}% of the pixels differ")
    check(fraction > 0.02, "an open peel changes the image")
    if not os.path.isfile(baseline):
        check(False, f"no baseline {baseline}; the image is {path}")
    else:
        want = png(baseline).astype(float)
        if want.shape != opened.shape:
            check(False, f"the image is {opened.shape}, the baseline {want.shape}")
        else:
            delta = opened - want
            rmse = float(numpy.sqrt((delta ** 2).mean()))
            differing = float((numpy.abs(delta).max(axis=-1) > 0).mean())
            print(f"against the baseline: RMSE {rmse:.3f} (bound 0.5), "
                  f"{100 * differing:.2f}% of the pixels differ (bound 1%)")
            check(rmse <= 0.5 and differing <= 0.01,
                  f"the open peel matches the baseline; the image is {path}")

    # A second peel (More Peels), on the other side of the top: it opens
    # the surface there too; without it the image is the one peel's again.
    second = servermanager._getPyProxy(servermanager.CreateProxy("peelaway_peels", "Peel"))
    for name, value in scene.PEEL.items():
        setattr(second, name, value)
    second.SurfacePoint = [10.0, 20.0, 27.0]
    second.Normal = [-0.5, 0.0, 1.0]
    second.HalfExtents = [6.0, 6.0, 8.0]
    second.Depth = 5.0
    display.MorePeels = [second]
    two, _ = shot(view, output, "two-peels")
    most, fraction = difference(two, opened)
    print(f"two peels against one: {100 * fraction:.1f}% of the pixels differ")
    check(fraction > 0.02, "a second peel changes the image")
    display.MorePeels = []
    one, _ = shot(view, output, "one-peel-again")
    most, fraction = difference(one, opened)
    check(most == 0, "without the second peel: the one peel's image again")

    # A curling flap (the Peel's Template Type) draws another flap.
    display.Peel.TemplateType = "Curl"
    curled, _ = shot(view, output, "curl")
    most, fraction = difference(curled, opened)
    print(f"curl against the rigid flap: {100 * fraction:.1f}% of the pixels differ")
    check(fraction > 0.02, "a curling flap changes the image")
    display.Peel.TemplateType = "Rigid"

    # The Angle animated as ParaView's animation view animates it: a
    # key-frame track on the Peel's property, from closed to open.
    track = pvs.GetAnimationTrack("Angle", proxy=display.Peel)
    start, end = pvs.CompositeKeyFrame(), pvs.CompositeKeyFrame()
    start.KeyTime, start.KeyValues = 0.0, [0.0]
    end.KeyTime, end.KeyValues = 1.0, [180.0]
    track.KeyFrames = [start, end]
    animation = pvs.GetAnimationScene()
    animation.ViewModules = [view]
    animation.StartTime, animation.EndTime = 0.0, 1.0
    frames = []
    for time in (0.0, 0.25, 0.5, 0.75, 1.0):
        animation.AnimationTime = time
        angle = display.Peel.Angle
        frames.append(angle)
        image, _ = shot(view, output, f"animated-{int(time * 100):03d}")
        if time == 0.0:
            most, fraction = difference(image, plain)
            check(most <= 1 and fraction < 0.001, "the animation's first frame is closed")
    print("animated angles: " + ", ".join(f"{a:.0f}" for a in frames))
    check([round(a) for a in frames] == [0, 45, 90, 135, 180],
          "the animation track sets the Peel's Angle")
    track.KeyFrames = []
    display.Peel.Angle = scene.PEEL["Angle"]

    # The flap turns with the camera: from another side the open peel is
    # drawn differently from the first view's peel seen from there.
    camera = view.GetActiveCamera()
    camera.Azimuth(50.0)
    turned, _ = shot(view, output, "turned")
    display.PeelEnabled = 0
    turned_plain, _ = shot(view, output, "turned-plain")
    most, fraction = difference(turned, turned_plain)
    check(fraction > 0.02, "after the camera turns, the peel is still drawn")

    # A large flap folded right over: the bounds the representation gives
    # the view hold it, so that a camera reset keeps all of it in the frame.
    display.PeelEnabled = 1
    display.Peel.HalfExtents = [14.0, 12.0, 14.0]
    display.Peel.Angle = 175.0
    view.ResetCamera()
    reset, path = shot(view, output, "reset")
    background = numpy.array(view.Background) * 255.0
    foreground = numpy.abs(reset - background).max(axis=-1) > 8
    foreground = foreground.reshape(SIZE[1], SIZE[0])
    border = numpy.concatenate([foreground[:2].ravel(), foreground[-2:].ravel(),
                                foreground[:, :2].ravel(), foreground[:, -2:].ravel()])
    print(f"camera reset with a large flap: {int(border.sum())} foreground pixels on the "
          f"border, {int(foreground.sum())} in all")
    check(foreground.sum() > 5000 and border.sum() == 0,
          f"after a camera reset the flap is in the frame; the image is {path}")
    # The view's window is closed before Python exits: left to pvpython's
    # exit, it ends in an X error (GLXBadContext) and exit status 1.
    pvs.Delete(view)
    return failures


if __name__ == "__main__":
    # No sys.exit: under pvbatch every rank must reach MPI's finalize. The
    # caller looks for the verdict line.
    print("TestPeelVolumeRepresentation: " +
          ("passed" if main(*sys.argv[1:5]) == 0 else "FAILED"))
