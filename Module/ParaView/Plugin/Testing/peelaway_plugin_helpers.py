"""Helpers that the plugin's tests share: PNG images as arrays; and for the
GUI tests (TestPeelAwayPluginGUI.py, TestPeelVolumeRepresentationGUI.py)
the step runner, proxy property values, the render view's box widgets, and
screen captures (xwd -root) with the render view found on them. A GUI
test's state carries the output folder (output), the captures by name
(screens), the view (view) and the failures."""

import os
import struct
import subprocess
import sys
import traceback
import types

import numpy

# The box widget's properties for the Peel's box.
WIDGET_FUNCTIONS = {"BoxPosition": "Position", "BoxRotation": "Rotation", "BoxScale": "Scale"}


def values(proxy, name):
    prop = proxy.GetProperty(name)
    return [prop.GetElement(i) for i in range(prop.GetNumberOfElements())] if prop else None


def close(a, b, tol=1e-6):
    return a is not None and b is not None and len(a) == len(b) and \
        all(abs(x - y) <= tol * max(1.0, abs(y)) for x, y in zip(a, b))


def box_widgets(view):
    hidden = view.SMProxy.GetProperty("HiddenRepresentations")
    return [hidden.GetProxy(i) for i in range(hidden.GetNumberOfProxies())
            if hidden.GetProxy(i).GetXMLName() == "BoxWidgetRepresentation"]


def capture(state, name):
    """The whole X screen (xwd -root) as an RGB array, saved as screen_<name>.png."""
    path = os.path.join(state.output, f"screen_{name}.xwd")
    subprocess.run(["xwd", "-root", "-silent", "-out", path], check=True, timeout=30)
    with open(path, "rb") as f:
        data = f.read()
    os.remove(path)
    header = struct.unpack(">25I", data[:100])
    size, width, height, byte_order = header[0], header[4], header[5], header[7]
    bits, line, colours = header[11], header[12], header[19]
    if bits not in (24, 32):
        raise RuntimeError(f"xwd: {bits} bits per pixel")
    step = bits // 8
    pixels = numpy.frombuffer(data, numpy.uint8, count=line * height,
                              offset=size + 12 * colours).reshape(height, line)
    pixels = pixels[:, :width * step].reshape(height, width, step)
    rgb = pixels[:, :, 2::-1] if byte_order == 0 else pixels[:, :, step - 3:]
    rgb = numpy.ascontiguousarray(rgb)
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(rgb[::-1].reshape(-1, 3).copy()))
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(state.output, f"screen_{name}.png"))
    writer.SetInputData(image)
    writer.Write()
    state.screens[name] = rgb
    return rgb


def view_on_screen(state, rgb):
    """The render view's pixels on the screen: where its background colour is."""
    background = numpy.array([round(255 * c) for c in state.view.Background])
    mask = (numpy.abs(rgb.astype(int) - background) <= 2).all(axis=2)
    rows, cols = numpy.nonzero(mask)
    width, height = state.view.ViewSize
    if rows.size == 0:
        return None
    found = (cols.max() - cols.min() + 1, rows.max() - rows.min() + 1)
    if abs(found[0] - width) > 2 or abs(found[1] - height) > 2:
        say(f"view background spans {found} pixels on the screen, the view is {width} x {height}")
        return None
    return rows.min(), cols.min(), height, width


def render_view(size):
    """A render view of the tests' look: size pixels, no orientation axes,
    the tests' dark background (not the colour palette's)."""
    import paraview.simple as pvs
    view = pvs.CreateRenderView()
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.1, 0.1, 0.15]
    return view


def png(path):
    """A PNG file's RGB pixels, one row per pixel."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    n = data.GetPointData().GetScalars().GetNumberOfComponents()
    return vtk_to_numpy(data.GetPointData().GetScalars()).reshape(-1, n)[:, :3]


def run_steps(name, steps, say, fields):
    """Runs the next of a GUI test's steps. paraview runs the test's script
    once per step (at start-up, then from the Python shell as the test XML
    replays it), so the state lives in a module of this name; fields are its
    further attributes (None at first). After a failure only the last step
    runs; the last says "passed" or "FAILED", and a failure ends paraview
    with exit status 1 (--exit gives 0)."""
    state = sys.modules.get(name)
    if state is None:
        state = types.ModuleType(name)
        state.step, state.failures, state.screens = 0, [], {}
        for field in fields:
            setattr(state, field, None)
        state.output = os.environ.get("PEELAWAY_GUI_OUTPUT", ".")
        os.makedirs(state.output, exist_ok=True)
        sys.modules[name] = state
    step = steps[state.step]
    state.step += 1
    say(f"step {state.step - 1}: {step.__name__[5:]}")
    if not state.failures or step is steps[-1]:
        try:
            step(state)
        except Exception:
            state.failures.append(f"{step.__name__}: {traceback.format_exc()}")
            say(f"FAILED: {state.failures[-1]}")
    if step is steps[-1]:
        say("FAILED" if state.failures else "passed")
        if state.failures:
            os._exit(1)
