"""The Peel Volume representation in pvpython or pvbatch: ParaView's volume
representation of image data drawn by vtkPeelVolumeMapper, with the peel on
its properties (Peel, PeelEnabled, ...). It is offered for image data; with
the peel closed (angle 0) it draws what it draws with the peel off, up to
rounding; opened, it changes the image where the peel is, follows the
view's camera, keeps a large flap in the frame when the camera is reset,
and matches the baseline image (needs an X display). Under the Volume
representation's Isosurface and Slice blend modes and its Use Transfer 2D
the closed peel draws what the peel off draws, and an open one changes
it, and so for two components drawn as luminance and alpha (Map Scalars
with Multi Components Mapping). A pick on the view
(peelaway_paraview, run where the data is) finds the first visible surface
under the pixel, through the opening where the view shows one, and places
the peel there: the opening then lies under the pixel. On several ranks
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
from peelaway_pick_checks import Volume, check_surface, display_position
from peelaway_plugin_helpers import png, render_view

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


def peeled_setting(view, display, output, check, name, what, plain):
    """A volume setting under the peel (set on the display): in effect (the
    image without the peel differs from plain), at angle 0 that image up to
    rounding, and an open peel changes it."""
    display.PeelEnabled = 0
    setting_plain, _ = shot(view, output, name + "-plain")
    most, fraction = difference(setting_plain, plain)
    check(fraction > 0.05, f"{what}: the setting is in effect")
    display.PeelEnabled = 1
    display.Peel.Angle = 0.0
    closed, _ = shot(view, output, name + "-closed")
    most, fraction = difference(setting_plain, closed)
    print(f"{what}, angle 0 against the peel off: max {most:.0f}, "
          f"{100 * fraction:.3f}% of the pixels")
    check(most <= 1 and fraction < 0.001,
          f"{what} at angle 0: the image without the peel, up to rounding")
    display.Peel.Angle = scene.PEEL["Angle"]
    opened, path = shot(view, output, name)
    most, fraction = difference(setting_plain, opened)
    print(f"{what}, open peel against the peel off: {100 * fraction:.1f}% of the pixels differ")
    check(fraction > 0.02, f"{what}: an open peel changes the image; the image is {path}")


def distributed(view, display, output, ranks):
    """Several ranks: one warning, and the image without the peel."""
    display.PeelEnabled = 0
    plain, _ = shot(view, output, "ranks-plain")
    display.PeelEnabled = 1
    opened, _ = shot(view, output, "ranks-peel")
    shot(view, output, "ranks-peel-again")
    import peelaway_paraview
    missed = peelaway_paraview.PickPeelSurface(display, view, SIZE[0] // 2, SIZE[1] // 2) is None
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
    picks_said = text.count("picks its surface only when one rank holds the whole volume")
    print(f"{ranks} ranks: a surface pick misses: {missed}, said {picks_said} time(s)")
    if not missed or picks_said != 1:
        print(f"FAILED: on {ranks} ranks a surface pick picks nothing and says why once")
        failures += 1
    pvs.Delete(view)
    return failures


def distance_to(mask, row, col):
    """Pixels from (row, col) to the nearest pixel of the mask."""
    where = numpy.argwhere(mask)
    return numpy.hypot(*(where - (row, col)).T).min() if len(where) else 1e9


def pick_pixels(plain, opened, background):
    """Display (x, y), the images' column and row (png gives the rows bottom
    up, as VTK's display y counts), of two pixels: on the intact surface,
    the farthest from both the background and what the peel changes; and in
    the opening, the darkest of what the peel changes clearly (its floor)."""
    plain, opened = (image.reshape(SIZE[1], SIZE[0], 3) for image in (plain, opened))
    background_mask = numpy.abs(plain - background).max(axis=-1) <= 8
    changed = numpy.abs(opened - plain).max(axis=-1) > 0
    best, intact = -1.0, None
    for row in range(10, SIZE[1] - 10, 5):
        for col in range(10, SIZE[0] - 10, 5):
            if background_mask[row, col] or changed[row, col]:
                continue
            score = min(distance_to(background_mask, row, col), distance_to(changed, row, col))
            if score > best:
                best, intact = score, (col, row)
    # 5 x 5 means, so that one dark pixel does not decide.
    brightness = opened.sum(axis=-1)
    kernel = numpy.ones(5) / 5.0
    for axis in (0, 1):
        brightness = numpy.apply_along_axis(numpy.convolve, axis, brightness, kernel, "same")
    inner = (numpy.abs(opened - plain).max(axis=-1) > 40) & ~background_mask
    inner[:5], inner[-5:], inner[:, :5], inner[:, -5:] = False, False, False, False
    row, col = numpy.unravel_index(numpy.where(inner, brightness, numpy.inf).argmin(), inner.shape)
    return intact, best, (int(col), int(row))


def surface_picks(view, display, phantom, plain, opened, output, check):
    """Picks of the open peel's view: on the intact surface, in the opening
    (through it), and a placement that moves the opening under the pixel."""
    import peelaway_paraview
    volume = Volume(phantom, "Density", pvs.GetOpacityTransferFunction("Density").Points)
    background = numpy.array(view.Background) * 255.0
    (x, y), distance, (ox, oy) = pick_pixels(plain, opened, background)
    print(f"intact surface pixel ({x}, {y}), {distance:.0f} px from the background and the "
          f"peel's pixels; opening pixel ({ox}, {oy})")
    picked = peelaway_paraview.PickPeelSurface(display, view, x, y)
    check_surface(view, volume, picked, x, y, "pick on the intact surface", check)
    # In the opening the pick goes through it, deeper than the unpeeled
    # surface there.
    through = peelaway_paraview.PickPeelSurface(display, view, ox, oy)
    display.PeelEnabled = 0
    shot(view, output, "pick-plain")
    unpeeled = peelaway_paraview.PickPeelSurface(display, view, ox, oy)
    display.PeelEnabled = 1
    check_surface(view, volume, unpeeled, ox, oy, "pick there with the peel off", check)
    eye = numpy.array(view.GetActiveCamera().GetPosition())
    if check(through is not None and unpeeled is not None, "picks in the opening hit"):
        deeper = (numpy.linalg.norm(numpy.array(through[0]) - eye) -
                  numpy.linalg.norm(numpy.array(unpeeled[0]) - eye))
        print(f"pick in the opening: {deeper:.2f} units deeper than the unpeeled surface "
              f"(the peel's depth is {scene.PEEL['Depth']})")
        check(deeper > 0.5 * scene.PEEL["Depth"], "the pick in the opening goes through it")
    # A miss leaves the peel as it was.
    check(peelaway_paraview.PickPeelSurface(display, view, 2, 2) is None,
          "a pick on the background misses")
    # Placing the peel at the intact pixel opens the surface there.
    shot(view, output, "pick-before")
    check(peelaway_paraview.PlacePeelOnSurface(display, view, x, y), "the placement hits")
    placed, path = shot(view, output, "pick-placed")
    row, col = y, x
    window = numpy.abs(placed - plain).reshape(SIZE[1], SIZE[0], 3)[row - 3:row + 4, col - 3:col + 4].max(axis=-1)
    print(f"after the placement the pixels around the click differ from the unpeeled "
          f"image by {window.mean():.1f} levels on average")
    check(numpy.allclose(list(display.Peel.SurfacePoint), picked[0]) and window.mean() > 10,
          f"the placed peel opens the surface under the pixel; the image is {path}")
    display.Peel.SurfacePoint = scene.PEEL["SurfacePoint"]
    display.Peel.Normal = scene.PEEL["Normal"]


def main(plugin, output, baseline, server=None):
    os.makedirs(output, exist_ok=True)
    if server:
        # A client of a pvserver (host:port): the plugin on both sides; the
        # data and the GPU peel are the server's, the image comes back.
        host, port = server.rsplit(":", 1)
        pvs.Connect(host, int(port))
        pvs.LoadPlugin(plugin, remote=True, ns=globals())
        # Rendered on the server whatever the data's size (small data is
        # otherwise delivered to the client and drawn there): the client
        # then holds no data, only the images and the bounds it is given.
        pvs.GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0.0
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
        return ok

    phantom = globals()["PeelPhantom"](Dimensions=scene.DIMENSIONS)
    view = render_view(SIZE)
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

    surface_picks(view, display, phantom, plain, opened, output, check)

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

    # Aligned with the phantom's bone shell (its label image, the source's
    # second output, as the Peel Feature Mask): the peel follows the
    # feature, which changes the image; back to Axis, the open peel's image.
    display.PeelFeatureMask = servermanager.OutputPort(phantom, 1)
    display.PeelFeatureLabel = scene.FEATURE_LABEL
    display.PeelAlignment = "Feature"
    aligned, path = shot(view, output, "feature-aligned")
    most, fraction = difference(aligned, opened)
    print(f"feature-aligned against the axis-aligned peel: {100 * fraction:.1f}% of the "
          f"pixels differ")
    check(fraction > 0.01, f"feature alignment changes the image; the image is {path}")
    display.PeelAlignment = "Axis"
    axis, _ = shot(view, output, "axis-again")
    most, fraction = difference(axis, opened)
    check(most == 0, "back to Axis alignment: the open peel's image again")

    # Isosurface blending (the Volume representation's Blend Mode and
    # Isosurfaces): at angle 0 the isosurfaces without the peel, open they
    # are peeled too.
    display.BlendMode = "Isosurface"
    display.IsosurfaceValues = [100.0, 225.0]
    peeled_setting(view, display, output, check, "isosurface", "isosurfaces", plain)

    # Slice blending (Blend Mode Slice with the Volume representation's
    # Slice Type plane, which reaches Peel Volume's property too): a plane
    # across the peel's cut, face on to the view's vertical.
    display.BlendMode = "Slice"
    display.SliceFunction.Origin = [19.5, 17.5, 25.0]
    display.SliceFunction.Normal = [0.0, 0.0, 1.0]
    peeled_setting(view, display, output, check, "slice", "slice blending", plain)
    display.BlendMode = "Composite"

    # A 2D transfer function (the Volume representation's Use Transfer 2D,
    # against the gradient magnitude): one box over the upper three
    # quarters of the scalar range and every gradient. At angle 0 the
    # image without the peel; open, peeled too.
    display.PeelEnabled = 0
    composite_plain, _ = shot(view, output, "composite-plain")
    display.PeelEnabled = 1
    table = pvs.GetTransferFunction2D("Density")
    display.TransferFunction2D = table
    display.UseTransfer2D = 1
    display.UseGradientForTransfer2D = 1
    pvs.Render(view)
    x0, x1, y0, y1 = table.Range
    table.Boxes = [x0 + 0.25 * (x1 - x0), y0, 0.75 * (x1 - x0), y1 - y0, 1.0, 0.8, 0.6, 0.6]
    peeled_setting(view, display, output, check, "transfer2d", "a 2D transfer function",
                   composite_plain)
    display.UseTransfer2D = 0

    # Two components as luminance and alpha (the Volume representation's
    # Map Scalars with Multi Components Mapping: dependent components): the
    # density coloured by the colour map, opaque by twice the density. Every
    # component is read through the peel.
    two = pvs.PythonCalculator(Input=phantom, ArrayName="LuminanceAlpha")
    two.Expression = ("numpy.stack([inputs[0].PointData['Density'], "
                      "numpy.minimum(2.0 * inputs[0].PointData['Density'], 250.0)], axis=1)")
    pvs.Hide(phantom, view)
    la = pvs.Show(two, view)
    la.Representation = "Peel Volume"
    pvs.ColorBy(la, ("POINTS", "LuminanceAlpha"))
    la.MapScalars = 1
    la.MultiComponentsMapping = 1
    la.Shade = 1
    for name, value in scene.PEEL.items():
        setattr(la.Peel, name, value)
    peeled_setting(view, la, output, check, "luminance-alpha", "luminance and alpha",
                   composite_plain)
    pvs.Hide(two, view)
    pvs.Show(phantom, view)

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

    # A wide flap folded right over, out beyond the volume's -x face (a
    # Fixed box whose hinge runs along that face's top: the flap, the top
    # 11 units, all of x in [0, 39], lands on x in [-39, 0]), far outside the
    # data's bounding sphere: the bounds the representation gives the view
    # hold it, so that a camera reset keeps all of it in the frame. (With
    # a pvserver the client's props hold no data, so only those bounds can.)
    display.PeelEnabled = 1
    display.Peel.OrientationMode = "Fixed (box)"
    display.Peel.BoxPosition = [-45.0, 0.0, 8.0]
    display.Peel.BoxRotation = [0.0, 0.0, 0.0]
    display.Peel.BoxScale = [90.0, 36.0, 24.0]
    display.Peel.Angle = 175.0
    background = numpy.array(view.Background) * 255.0
    # The camera reset frames every visible prop's bounds (the mapper's too);
    # Zoom to Data frames only the bounds the representation gives the view.
    for name, frame in (("reset", view.ResetCamera),
                        ("zoom-to-data", lambda: view.SMProxy.ZoomTo(display.SMProxy))):
        view.CameraPosition = [48.0, -30.0, 62.0]
        view.CameraFocalPoint = [19.5, 17.5, 22.0]
        frame()
        image, path = shot(view, output, name)
        foreground = (numpy.abs(image - background).max(axis=-1) > 8).reshape(SIZE[1], SIZE[0])
        border = numpy.concatenate([foreground[:2].ravel(), foreground[-2:].ravel(),
                                    foreground[:, :2].ravel(), foreground[:, -2:].ravel()])
        print(f"{name} with a large flap: {int(border.sum())} foreground pixels on the "
              f"border, {int(foreground.sum())} in all")
        check(foreground.sum() > 5000 and border.sum() == 0,
              f"after {name} the flap is in the frame; the image is {path}")
    # The view's window is closed before Python exits: left to pvpython's
    # exit, it ends in an X error (GLXBadContext) and exit status 1.
    pvs.Delete(view)
    return failures


if __name__ == "__main__":
    # No sys.exit: under pvbatch every rank must reach MPI's finalize. The
    # caller looks for the verdict line.
    print("TestPeelVolumeRepresentation: " +
          ("passed" if main(*sys.argv[1:5]) == 0 else "FAILED"))
