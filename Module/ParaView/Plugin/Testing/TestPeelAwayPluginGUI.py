"""The PeelAway plugin in ParaView's Qt GUI: a smoke test that the GUI loads
the plugin and shows the Peel's box widget (the PropertyGroup with
panel_widget="InteractiveBox") in the render view for the active Peel
Deform filter.

Run inside the `paraview` executable, under an X server (xvfb-run), with
TestPeelAwayPluginGUI.xml replaying the steps:

    PEELAWAY_PLUGIN=<PeelAway.so> PEELAWAY_GUI_OUTPUT=<folder> \\
      paraview --dr --data-directory=<this folder> \\
        --script=<this folder>/TestPeelAwayPluginGUI.py \\
        --test-script=<this folder>/TestPeelAwayPluginGUI.xml --exit

--script runs step 0 when the GUI starts; the XML runs this file again from
the Python shell for each further step, letting the GUI process its events
(and repaint) in between. The steps:

  0. load the plugin; Peel Phantom -> Peel Deform with the Peel's
     Orientation Mode Fixed (box) and a box; show it, make it active.
  1. "shown": in the active view's HiddenRepresentations (where the GUI's
     interactive widgets live) there is a BoxWidgetRepresentation linked to
     the Peel (its Position/Rotation/Scale follow BoxPosition/BoxRotation/
     BoxScale, also when they change), visible and enabled, its VTK widget
     enabled and in the view's renderer, its box where the properties put
     it. The screen is captured (xwd -root). Then Orientation Mode is set
     to View Dependent (the box group's visibility decorator hides it).
  2. "hidden": the widget is invisible; screen captured; back to Fixed.
  3. "reshown": visible again; screen captured; the filter is deleted.
  4. "deleted": no visible box widget is left in the view; screen captured.
     The pixel test: within the render view on the screen (found by its
     background colour, of the view's size) the widget's light grey/white
     pixels inside the box's projection are there when shown and reshown
     (at least MIN_WIDGET_PIXELS more than hidden), nearly all new light
     pixels lie inside that projection, and they are gone when hidden or
     deleted. Prints "TestPeelAwayPluginGUI: passed" or "... FAILED" last;
     on failure paraview exits with status 1.

The screen captures are written to PEELAWAY_GUI_OUTPUT as screen_<step>.png.
Output goes to the terminal (sys.__stdout__), not to the Python shell.
"""

import os
import sys

import numpy

import paraview.simple as pvs

from peelaway_plugin_helpers import (WIDGET_FUNCTIONS, box_widgets, capture, close,
                                     run_steps, values, view_on_screen)

MIN_WIDGET_PIXELS = 150   # light pixels the box adds to the view (about 1900 seen)
INSIDE_FRACTION = 0.9     # of the new light pixels, inside the box's projection
MARGIN = 12               # pixels around the projection (the handles' spheres)
BOX = {"BoxPosition": [8.0, 6.0, 14.0], "BoxRotation": [0.0, 10.0, 30.0],
       "BoxScale": [24.0, 20.0, 22.0]}

out = sys.__stdout__


def say(text):
    out.write(f"TestPeelAwayPluginGUI: {text}\n")
    out.flush()


def fail(state, text):
    state.failures.append(text)
    say(f"FAILED: {text}")


def find_widget(state):
    """The box widget linked to the Peel (by its values, then checked by a change)."""
    peel = state.deform.Peel
    for widget in box_widgets(state.view):
        if all(close(values(widget, f), list(getattr(peel, p))) for p, f in WIDGET_FUNCTIONS.items()):
            return widget
    return None


def expected_bounds(position, rotation, scale):
    """Bounds of the unit box placed as ParaView's box widget places it."""
    from vtkmodules.vtkCommonTransforms import vtkTransform
    t = vtkTransform()
    t.Translate(position)
    t.RotateZ(rotation[2])
    t.RotateX(rotation[0])
    t.RotateY(rotation[1])
    t.Scale(scale)
    corners = numpy.array([t.TransformPoint(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)])
    return [v for i in range(3) for v in (corners[:, i].min(), corners[:, i].max())]


def check_widget(state, visible):
    widget = state.widget
    shown = values(widget, "Visibility") == [1] and values(widget, "Enabled") == [1]
    cso = widget.GetClientSideObject()
    rep = widget.GetClientSideObject().GetRepresentation()
    vtk_shown = bool(cso.GetEnabled()) and bool(rep.GetVisibility())
    say(f"box widget {widget.GetXMLName()} (id {widget.GetGlobalIDAsString()}): Visibility "
        f"{values(widget, 'Visibility')}, Enabled {values(widget, 'Enabled')}; "
        f"{cso.GetClassName()} enabled {cso.GetEnabled()}, {rep.GetClassName()} visible "
        f"{rep.GetVisibility()}")
    if shown != visible or vtk_shown != visible:
        fail(state, f"the box widget is {'not ' if visible else ''}shown, expected "
                    f"{'shown' if visible else 'hidden'}")


def projection(state):
    """The box's projection on the screen (rows, columns), with MARGIN."""
    from vtkmodules.vtkRenderingCore import vtkCoordinate
    b = state.box_bounds
    renderer = state.renderer
    coordinate = vtkCoordinate()
    coordinate.SetCoordinateSystemToWorld()
    xs, ys = [], []
    for x in b[0:2]:
        for y in b[2:4]:
            for z in b[4:6]:
                coordinate.SetValue(x, y, z)
                d = coordinate.GetComputedDoubleDisplayValue(renderer)
                xs.append(d[0])
                ys.append(d[1])
    top, left, height, width = state.view_rect
    r0 = top + height - 1 - int(max(ys)) - MARGIN
    r1 = top + height - 1 - int(min(ys)) + MARGIN
    c0 = left + int(min(xs)) - MARGIN
    c1 = left + int(max(xs)) + MARGIN
    return max(r0, top), min(r1, top + height - 1), max(c0, left), min(c1, left + width - 1)


def light(rgb):
    """The widget's pixels: white lines, light grey spheres (not the orange outline)."""
    lo = rgb.min(axis=2).astype(int)
    hi = rgb.max(axis=2).astype(int)
    return (lo >= 150) & (hi - lo <= 40)


def pixel_test(state):
    shown = state.screens.get("shown")
    if shown is None or state.view_rect is None:
        fail(state, "no screen capture of the shown widget in the view")
        return
    top, left, height, width = state.view_rect
    r0, r1, c0, c1 = projection(state)
    say(f"render view on the screen: rows {top}-{top + height - 1}, columns "
        f"{left}-{left + width - 1}; the box's projection rows {r0}-{r1}, columns {c0}-{c1}")
    view = numpy.zeros(shown.shape[:2], bool)
    view[top:top + height, left:left + width] = True
    box = numpy.zeros_like(view)
    box[r0:r1 + 1, c0:c1 + 1] = True
    counts = {}
    for name, rgb in state.screens.items():
        counts[name] = int((light(rgb) & box).sum())
    say("light pixels inside the box's projection: " +
        ", ".join(f"{n} {c}" for n, c in counts.items()))
    hidden = counts.get("hidden")
    if hidden is None:
        fail(state, "no screen capture with the box hidden")
        return
    for name in ("shown", "reshown"):
        if counts.get(name, 0) - hidden < MIN_WIDGET_PIXELS:
            fail(state, f"{name}: the box widget adds {counts.get(name, 0) - hidden} light pixels "
                        f"to the view (at least {MIN_WIDGET_PIXELS})")
    new = light(shown) & ~light(state.screens["hidden"]) & view
    inside = int((new & box).sum())
    say(f"new light pixels in the view when shown: {int(new.sum())}, {inside} inside the box's "
        f"projection")
    if new.sum() == 0 or inside < INSIDE_FRACTION * new.sum():
        fail(state, "the pixels the widget adds are not where the box is")
    if "deleted" in counts and counts["deleted"] - hidden > MIN_WIDGET_PIXELS // 3:
        fail(state, f"after deleting the filter {counts['deleted'] - hidden} more light pixels "
                    f"than with the box hidden")


def step_setup(state):
    # (ns: the new proxies' functions go into paraview.simple)
    pvs.LoadPlugin(os.environ["PEELAWAY_PLUGIN"], remote=False, ns=vars(pvs))
    phantom = pvs.PeelPhantom(Dimensions=[40, 36, 32])
    deform = pvs.PeelDeform(Input=phantom)
    deform.Peel.OrientationMode = "Fixed (box)"
    for name, value in BOX.items():
        setattr(deform.Peel, name, value)
    view = pvs.GetActiveViewOrCreate("RenderView")
    display = pvs.Show(deform, view)
    display.SetRepresentationType("Outline")
    display.AmbientColor = [1.0, 0.5, 0.0]
    display.DiffuseColor = [1.0, 0.5, 0.0]
    view.OrientationAxesVisibility = 0
    pvs.SetActiveSource(deform)
    view.CameraPosition = [20, 18, 16]
    view.CameraFocalPoint = [20, 18, 15]
    view.CameraViewUp = [0, 1, 0]
    camera = pvs.GetActiveCamera()
    camera.Azimuth(25)
    camera.Elevation(20)
    view.ResetCamera()
    pvs.Render(view)
    state.deform, state.view = deform, view
    say("plugin loaded; Peel Phantom -> Peel Deform (Fixed box) is the active source")


def step_shown(state):
    # (The screen as the GUI painted it before this step.)
    state.view_rect = view_on_screen(state, capture(state, "shown"))
    if state.view_rect is None:
        fail(state, "the render view is not found on the screen")
    if pvs.GetActiveSource() is not state.deform:
        fail(state, "the Peel Deform is not the active source")
    widget = find_widget(state)
    if widget is None:
        found = [(w.GetXMLName(), {f: values(w, f) for f in WIDGET_FUNCTIONS.values()})
                 for w in box_widgets(state.view)]
        raise RuntimeError(f"no box widget for the Peel in the view (box widgets there: {found})")
    state.widget = widget
    check_widget(state, True)
    cso = widget.GetClientSideObject()
    view_cso = state.view.GetClientSideObject()
    state.renderer = cso.GetWidget().GetCurrentRenderer()
    if state.renderer not in (view_cso.GetRenderer(), view_cso.GetNonCompositedRenderer()):
        fail(state, "the box widget is not in the view's renderer")
    rep = widget.GetClientSideObject().GetRepresentation()
    state.box_bounds = list(rep.GetBounds())
    expected = expected_bounds(BOX["BoxPosition"], BOX["BoxRotation"], BOX["BoxScale"])
    say(f"box widget bounds {[round(v, 3) for v in state.box_bounds]}, from the Peel's box "
        f"{[round(v, 3) for v in expected]}")
    if not close(state.box_bounds, expected, 1e-4):
        fail(state, "the box widget is not where BoxPosition/BoxRotation/BoxScale put it")
    # The link: a new box on the Peel moves the widget's box, then back.
    peel = state.deform.Peel
    peel.BoxScale = [30.0, 26.0, 28.0]
    moved = values(widget, "Scale")
    peel.BoxScale = BOX["BoxScale"]
    if not close(moved, [30.0, 26.0, 28.0]) or not close(values(widget, "Scale"), BOX["BoxScale"]):
        fail(state, f"the box widget's Scale does not follow BoxScale ({moved})")
    peel.OrientationMode = "View Dependent"
    pvs.Render(state.view)


def step_hidden(state):
    check_widget(state, False)
    capture(state, "hidden")
    state.deform.Peel.OrientationMode = "Fixed (box)"
    pvs.Render(state.view)


def step_reshown(state):
    check_widget(state, True)
    capture(state, "reshown")
    pvs.Delete(state.deform)
    state.deform = None
    pvs.Render(state.view)


def step_deleted(state):
    if state.widget is None:
        return
    left = [w for w in box_widgets(state.view)
            if values(w, "Visibility") == [1] or values(w, "Enabled") == [1]]
    ours = state.widget in box_widgets(state.view)
    say(f"after deleting the filter: its box widget {'still' if ours else 'no longer'} in the "
        f"view, {len(left)} visible box widgets")
    if left:
        fail(state, "a box widget is still shown after deleting the filter")
    capture(state, "deleted")
    pixel_test(state)


STEPS = [step_setup, step_shown, step_hidden, step_reshown, step_deleted]


run_steps("_peelaway_gui_test", STEPS, say, ("deform", "view", "widget", "view_rect"))
