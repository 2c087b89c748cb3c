#!/usr/bin/env python3
"""Peel a volume interactively with the mouse and the keyboard.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/PeelViewer.py [--input head.nii.gz]

With no --input it shows the embedded default data, the procedural phantom
of vtkPeelPhantomSource; --input takes a NIfTI volume (with Debian's
mricron-data installed, /usr/share/mricron/templates/ch2.nii.gz works). The
viewer opens with the peel placed where a click at the window centre places
it. vtkPeelWidget does the peeling:

    left click on the volume    place the peel on the surface under the cursor
    left drag on the blue box   scale the peel's box
    left drag elsewhere         rotate the camera (right drag / wheel: zoom,
                                middle drag: pan)
    Up / Down                   peel angle plus / minus 5 degrees
    + / -                       cut depth plus / minus
    a                           animate the opening up to the current angle
    b                           show / hide the box outline
    s                           save a screenshot (PNG; its name is printed)
    q / e                       quit

The two sliders at the bottom set the angle and the depth and follow the
keys and the animation. --offscreen --output out.png renders the initial
view to a PNG without opening an interactive loop. Needs an X display
(Debian's VTK is built for X only): run it under xvfb-run on a machine
without one.
"""

import argparse
import os
import sys

import peelaway  # loads VTK's OpenGL rendering modules too
from peelaway_example_data import load_volume
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text rendering for the help)
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
from vtkmodules.vtkInteractionWidgets import vtkSliderRepresentation2D, vtkSliderWidget
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkRenderer,
    vtkRenderWindow,
    vtkRenderWindowInteractor,
    vtkTextActor,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)


def half_size(image):
    """Half the smallest side of the volume's bounds: the scale of the peel."""
    bounds = image.GetBounds()
    return min(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]) / 2.0


def make_volume(args):
    """The volume to peel (NIfTI or phantom) with its peel mapper and preset."""
    prop = vtkVolumeProperty()
    image, placement = load_volume(args.input, args.dimensions, prop)

    mapper = peelaway.vtkPeelVolumeMapper()
    mapper.SetInputData(image)
    # A fixed step, as RenderPeel.py takes: VTK's automatic adjustment would
    # coarsen the rays while dragging and make the cut surfaces flicker.
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5 * min(image.GetSpacing()))
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    if placement is not None:
        volume.SetUserMatrix(placement)  # the scanner's space, as 3D Slicer shows it
    return volume, image


def set_up_camera(renderer, volume, azimuth, elevation):
    """The camera of RenderPeel.py: the volume from the front, turned a little."""
    camera = renderer.GetActiveCamera()
    center = volume.GetCenter()
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0], center[1] - 1.0, center[2])
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(1.3)
    renderer.ResetCameraClippingRange()


def make_help_text(height):
    """The key and mouse bindings in the top left corner."""
    text = vtkTextActor()
    text.SetInput("\n".join([
        "click: place peel",
        "drag blue box: scale",
        "drag: rotate camera",
        "Up/Down: angle  +/-: depth",
        "a: animate  b: box",
        "s: screenshot  q: quit",
    ]))
    text_property = text.GetTextProperty()
    # Pixels, so keep the six lines within about a third of the window.
    text_property.SetFontSize(max(9, min(16, height // 28)))
    text_property.SetColor(0.9, 0.9, 0.8)
    text_property.SetVerticalJustificationToTop()
    text.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    text.GetPositionCoordinate().SetValue(0.02, 0.98)
    return text


def make_slider(interactor, title, low, high, value, x0, x1):
    """A horizontal slider along the bottom, from x0 to x1 (normalized)."""
    rep = vtkSliderRepresentation2D()
    rep.SetMinimumValue(low)
    rep.SetMaximumValue(high)
    rep.SetValue(value)
    rep.SetTitleText(title)
    rep.SetLabelFormat("%.0f" if high - low >= 20 else "%.1f")
    rep.GetPoint1Coordinate().SetCoordinateSystemToNormalizedDisplay()
    rep.GetPoint1Coordinate().SetValue(x0, 0.08)
    rep.GetPoint2Coordinate().SetCoordinateSystemToNormalizedDisplay()
    rep.GetPoint2Coordinate().SetValue(x1, 0.08)
    rep.SetSliderLength(0.03)
    rep.SetSliderWidth(0.03)
    rep.SetTubeWidth(0.008)
    rep.SetEndCapLength(0.01)
    rep.SetEndCapWidth(0.03)
    rep.SetTitleHeight(0.035)
    rep.SetLabelHeight(0.035)
    rep.GetSliderProperty().SetColor(1.0, 0.8, 0.2)
    rep.GetSelectedProperty().SetColor(1.0, 0.4, 0.2)
    widget = vtkSliderWidget()
    widget.SetInteractor(interactor)
    widget.SetRepresentation(rep)
    widget.SetAnimationModeToJump()
    # Above the peel widget (priority 0.5): a press on a slider is the
    # slider's, never a click that places the peel behind it.
    widget.SetPriority(0.6)
    return widget


def place_initial_peel(rep, window, image, angle):
    """Places the peel as a click at the window centre would, at the angle.

    Returns whether a surface was hit; if not, the peel stays where
    vtkPeelRepresentation.PlaceWidget puts it (top centre of the volume).
    """
    peel = rep.GetPeel()
    bounds = list(image.GetBounds())
    rep.PlaceWidget(bounds)
    # The proportions RenderPeel.py uses, the thesis's (0.6, 0.5, 0.6).
    half = half_size(image)
    peel.SetHalfExtents(0.6 * half, 0.5 * half, 0.6 * half)
    peel.SetDepth(0.4 * half)
    width, height = window.GetSize()
    hit = rep.PlaceAtDisplayPosition(width // 2, height // 2)
    peel.SetAngle(angle)
    return hit


def write_png(window, path):
    """Writes what the window shows to a PNG; its absolute path, or None on failure."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()  # re-renders into the back buffer: no stale frame
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.abspath(path))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    return None if writer.GetErrorCode() else os.path.abspath(path)


def next_screenshot_path(base):
    """base's name with the first unused number: peelviewer-000.png, ..."""
    stem, ext = os.path.splitext(base)
    ext = ext or ".png"
    number = 0
    while os.path.exists(f"{stem}-{number:03d}{ext}"):
        number += 1
    return f"{stem}-{number:03d}{ext}"


def connect_sliders(peel_widget, angle_slider, depth_slider):
    """Keeps the peel and the two sliders in sync, both ways."""
    peel = peel_widget.GetPeelRepresentation().GetPeel()
    angle_rep = angle_slider.GetRepresentation()
    depth_rep = depth_slider.GetRepresentation()

    def on_angle_slider(caller, event):
        """Slider to peel; the slider widget renders afterwards."""
        peel.SetAngle(angle_rep.GetValue())

    def on_depth_slider(caller, event):
        """Slider to peel; the slider widget renders afterwards."""
        peel.SetDepth(depth_rep.GetValue())

    def on_peel_changed(caller, event):
        """Keys and animation to sliders; the peel widget renders afterwards."""
        angle_rep.SetValue(peel.GetAngle())
        # "+" may go past the slider's end: widen it rather than show a value
        # the peel does not have.
        if peel.GetDepth() > depth_rep.GetMaximumValue():
            depth_rep.SetMaximumValue(peel.GetDepth())
        depth_rep.SetValue(peel.GetDepth())

    angle_slider.AddObserver(vtkCommand.InteractionEvent, on_angle_slider)
    depth_slider.AddObserver(vtkCommand.InteractionEvent, on_depth_slider)
    peel_widget.AddObserver(vtkCommand.InteractionEvent, on_peel_changed)
    on_peel_changed(None, None)


def add_screenshot_key(interactor, window, screenshot_base):
    """Binds "s": saves a numbered screenshot and prints its name.

    The peel widget's keys (Up, Down, plus, minus, "a", "b") are its own;
    "s" is not one of them, so it reaches this observer too.
    """

    def on_key(caller, event):
        """Saves a screenshot on "s"."""
        if caller.GetKeySym() != "s":
            return
        path = os.path.abspath(next_screenshot_path(screenshot_base))
        if write_png(window, path):
            print(f"wrote {path}", flush=True)
        else:
            print(f"error: could not write {path}", file=sys.stderr)

    interactor.AddObserver(vtkCommand.KeyPressEvent, on_key)


def positive_size(text):
    """argparse type: a window side in pixels."""
    value = int(text)
    if value < 16:
        raise argparse.ArgumentTypeError(f"window side must be at least 16 pixels: {text}")
    return value


def peel_angle(text):
    """argparse type: an angle in [0, 180] degrees."""
    value = float(text)
    if not 0.0 <= value <= 180.0:
        raise argparse.ArgumentTypeError(f"angle must lie in [0, 180] degrees: {text}")
    return value


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        epilog="Mouse and keys: click places the peel, drag on the blue box scales it, "
               "Up/Down angle, +/- depth, a animate, b box outline, s screenshot.")
    parser.add_argument("--input", help="NIfTI volume (default: the built-in phantom)")
    parser.add_argument("--output",
                        help="with --offscreen: the PNG to write (required); otherwise the "
                             "base name of the screenshots 's' saves, numbered "
                             "(default peelviewer.png: peelviewer-000.png, ...)")
    parser.add_argument("--offscreen", action="store_true",
                        help="render the initial view to --output and exit, no window loop")
    parser.add_argument("--size", type=positive_size, nargs=2, default=(600, 600),
                        metavar=("W", "H"), help="window size in pixels (default 600 600)")
    parser.add_argument("--angle", type=peel_angle, default=110.0,
                        help="initial peel angle in degrees, 0 to 180 (default 110)")
    parser.add_argument("--dimensions", type=positive_size, default=96,
                        help="phantom voxels per axis (default 96)")
    parser.add_argument("--azimuth", type=float, default=25.0,
                        help="camera azimuth, degrees (default 25)")
    parser.add_argument("--elevation", type=float, default=30.0,
                        help="camera elevation, degrees (default 30)")
    args = parser.parse_args(argv)
    if args.offscreen and not args.output:
        parser.error("--offscreen needs --output")
    # Checked before the slow part; VTK's own message for a missing folder
    # is "Ran out of disk space".
    folder = os.path.dirname(os.path.abspath(args.output or "."))
    if not os.path.isdir(folder):
        parser.error(f"--output: no such directory: {folder}")

    volume, image = make_volume(args)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0.1, 0.1, 0.15)
    set_up_camera(renderer, volume, args.azimuth, args.elevation)

    window = vtkRenderWindow()
    window.SetSize(*args.size)
    window.SetWindowName("PeelAway viewer")
    window.SetOffScreenRendering(1 if args.offscreen else 0)
    window.AddRenderer(renderer)
    renderer.AddViewProp(make_help_text(args.size[1]))

    # Widgets need an interactor even offscreen, where its loop never runs.
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    # Not the default vtkInteractorStyleSwitch: its "a" would switch the
    # mouse to moving the volume while the peel widget animates.
    interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())

    half = half_size(image)
    angle_slider = make_slider(interactor, "angle", 0.0, 180.0, args.angle, 0.05, 0.45)
    depth_slider = make_slider(interactor, "depth", 0.0, half, 0.4 * half, 0.55, 0.95)
    angle_slider.EnabledOn()
    depth_slider.EnabledOn()

    peel_widget = peelaway.vtkPeelWidget()
    peel_widget.SetInteractor(interactor)
    peel_widget.SetDepthStep(half / 20.0)
    rep = peel_widget.GetPeelRepresentation()
    rep.SetVolume(volume)
    rep.SetRenderer(renderer)
    volume.GetMapper().SetPeel(rep.GetPeel())
    peel_widget.EnabledOn()

    # The first render has no peel and no outline: the centre pick must see
    # the unpeeled surface, as a click on a fresh view would.
    volume.GetMapper().PeelEnabledOff()
    rep.OutlineVisibilityOff()
    window.Render()
    if not place_initial_peel(rep, window, image, args.angle):
        print("warning: no surface under the window centre; the peel starts on top",
              file=sys.stderr)
    volume.GetMapper().PeelEnabledOn()
    rep.OutlineVisibilityOn()
    connect_sliders(peel_widget, angle_slider, depth_slider)
    window.Render()

    if args.offscreen:
        if not write_png(window, args.output):
            raise SystemExit(f"error: could not write {os.path.abspath(args.output)}")
        print(f"wrote {os.path.abspath(args.output)}")
        return 0

    add_screenshot_key(interactor, window, args.output or "peelviewer.png")
    interactor.Initialize()
    interactor.Start()
    return 0


if __name__ == "__main__":
    sys.exit(main())
