"""The Peel Volume representation in ParaView's Qt GUI: the GUI offers it
for image data, draws the GPU peel in its render view, and shows the box
widget of the representation's Peel (Fixed orientation) as it does for the
Peel Deform filter's.

Run inside the `paraview` executable, under an X server (xvfb-run), with
TestPeelVolumeRepresentationGUI.xml replaying the steps (see
TestPeelAwayPluginGUI.py for how):

  0. load the plugin; Peel Phantom shown as Peel Volume, its Peel in Fixed
     (box) orientation on a box, the phantom the active source.
  1. "peel": the screen is captured (xwd -root); the box widget linked to
     the representation's Peel is in the view, shown. Peel Enabled off.
  2. "plain": captured again. The render view on the screen (found by its
     background colour) differs from step 1 where the peel is: at least
     MIN_PEEL_PIXELS pixels change. Peel Enabled on, the Peel View
     Dependent, placed away from the view's centre.
  3. "before": captured; then a click in the middle of the render view and
     P there, through the X server (xdotool), as a user gives them: the
     click focuses the view, P goes to the Peel's Surface Placement widget.
  4. "placed": the Peel's surface point and normal are the pick's: on the
     ray under the click, on the first visible surface, the normal facing
     the camera; captured, the view around the click differs from step 3
     (the opening is there now). Prints
     "TestPeelVolumeRepresentationGUI: passed" or "... FAILED" last; on
     failure paraview exits with status 1.

The screen captures are written to PEELAWAY_GUI_OUTPUT as screen_<step>.png.
"""

import os
import subprocess
import sys

import numpy

import paraview.simple as pvs

import peelaway_plugin_helpers as gui
from peelaway_pick_checks import Volume, check_surface

MIN_PEEL_PIXELS = 5000    # of the render view (about 14,000 seen)
# The peel before P places it: on the top, far from the view's middle.
AWAY = {"SurfacePoint": [8.0, 30.0, 31.0], "Normal": [0.0, 0.0, 1.0],
        "HalfExtents": [6.0, 6.0, 6.0], "Depth": 4.0}
MIN_OPENING_LEVELS = 10   # mean change around the click once the peel is there
BOX = {"BoxPosition": [8.0, 6.0, 14.0], "BoxRotation": [0.0, 10.0, 30.0],
       "BoxScale": [24.0, 20.0, 22.0]}

out = sys.__stdout__


def say(text):
    out.write(f"TestPeelVolumeRepresentationGUI: {text}\n")
    out.flush()


def fail(state, text):
    state.failures.append(text)
    say(f"FAILED: {text}")


def step_setup(state):
    pvs.LoadPlugin(os.environ["PEELAWAY_PLUGIN"], remote=False, ns=vars(pvs))
    phantom = pvs.PeelPhantom(Dimensions=[40, 36, 32])
    view = pvs.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    display = pvs.Show(phantom, view)
    if "Peel Volume" not in display.Representation.Available:
        fail(state, "the GUI does not offer Peel Volume for image data")
    display.Representation = "Peel Volume"
    pvs.ColorBy(display, ("POINTS", "Density"))
    pvs.GetOpacityTransferFunction("Density").Points = [0, 0, 0.5, 0, 60, 0, 0.5, 0,
                                                         250, 0.8, 0.5, 0]
    display.Shade = 1
    display.Peel.OrientationMode = "Fixed (box)"
    for name, value in BOX.items():
        setattr(display.Peel, name, value)
    display.Peel.Angle = 120.0
    pvs.SetActiveSource(phantom)
    pvs.Render(view)
    view.CameraPosition = [48.0, -30.0, 62.0]
    view.CameraFocalPoint = [19.5, 17.5, 22.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    pvs.Render(view)
    state.view, state.display, state.source = view, display, phantom
    say("plugin loaded; Peel Phantom shown as Peel Volume (Fixed box)")


def step_peel(state):
    rgb = gui.capture(state, "peel")
    state.view_rect = gui.view_on_screen(state, rgb)
    if state.view_rect is None:
        fail(state, "the render view is not found on the screen")
    peel = state.display.Peel
    widgets = [w for w in gui.box_widgets(state.view)
               if all(gui.close(gui.values(w, f), list(getattr(peel, p)))
                      for p, f in gui.WIDGET_FUNCTIONS.items())]
    shown = [w for w in widgets if gui.values(w, "Visibility") == [1]]
    say(f"box widgets of the representation's Peel: {len(widgets)}, shown {len(shown)}")
    if not shown:
        fail(state, "no box widget is shown for the representation's Peel")
    state.display.PeelEnabled = 0
    pvs.Render(state.view)


def step_plain(state):
    plain = gui.capture(state, "plain")
    if state.view_rect is None:
        return
    top, left, height, width = state.view_rect
    a = state.screens["peel"][top:top + height, left:left + width].astype(int)
    b = plain[top:top + height, left:left + width].astype(int)
    changed = int((numpy.abs(a - b).max(axis=2) > 8).sum())
    say(f"pixels of the render view that the peel changes: {changed}")
    if changed < MIN_PEEL_PIXELS:
        fail(state, f"the peel changes {changed} pixels of the view (at least {MIN_PEEL_PIXELS})")
    peel = state.display.Peel
    peel.OrientationMode = "View Dependent"
    for name, value in AWAY.items():
        setattr(peel, name, value)
    state.display.PeelEnabled = 1
    pvs.Render(state.view)


def step_before(state):
    gui.capture(state, "before")
    if state.view_rect is None:
        fail(state, "the render view is not found on the screen")
        return
    top, left, height, width = state.view_rect
    # Real X input, processed once this step returns.
    subprocess.run(["xdotool", "mousemove", "--sync", str(left + width // 2),
                    str(top + height // 2), "click", "1", "key", "p"], check=True, timeout=30)


def step_placed(state):
    placed = gui.capture(state, "placed")
    peel = state.display.Peel
    point, normal = list(peel.SurfacePoint), list(peel.Normal)
    say(f"the Peel after P: surface point {point}, normal {normal}")
    if gui.close(point, AWAY["SurfacePoint"]):
        fail(state, "P over the render view did not place the peel")
        return
    x, y = state.view.SMProxy.GetInteractor().GetEventPosition()
    volume = Volume(state.source, "Density", pvs.GetOpacityTransferFunction("Density").Points)

    def check(ok, what):
        if not ok:
            fail(state, what)
        return ok

    check_surface(state.view, volume, (point, normal), x, y, f"P at ({x}, {y})", check, say)
    if state.view_rect is None:
        return
    top, left, height, width = state.view_rect
    row, col = top + height - 1 - y, left + x
    a = state.screens["before"][row - 3:row + 4, col - 3:col + 4].astype(int)
    b = placed[row - 3:row + 4, col - 3:col + 4].astype(int)
    levels = float(numpy.abs(a - b).max(axis=2).mean())
    say(f"around the click the view changes by {levels:.1f} levels on average")
    if levels < MIN_OPENING_LEVELS:
        fail(state, f"the view around the click changes by {levels:.1f} levels "
             f"(at least {MIN_OPENING_LEVELS}): no opening there")


STEPS = [step_setup, step_peel, step_plain, step_before, step_placed]


gui.run_steps("_peelaway_representation_gui_test", STEPS, say,
              ("view", "display", "source", "view_rect"))
