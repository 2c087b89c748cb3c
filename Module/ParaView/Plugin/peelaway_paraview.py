"""PeelAway in ParaView's Python: placing a Peel Volume's peel by a pick.

Embedded in the PeelAway plugin: after ``LoadPlugin`` of the plugin,
``import peelaway_paraview``. A pick is a display position of a render
view, in pixels with the origin at the bottom left (VTK's display
coordinates). The pick runs where the data is (on the server, with a
pvserver), through the Peel Volume representation, so it hits what the view
shows: the opening's floor or the flap, never the material peeled away. The
view must have been rendered with its current camera.

    import peelaway_paraview
    peelaway_paraview.PlacePeelOnSurface(display, view, 200, 150)
"""

from paraview import servermanager


def _peel_volume(display):
    """The Peel Volume representation's own proxy inside a display."""
    prop = display.SMProxy.GetProperty("PeelEnabled")
    if prop is None:
        raise ValueError("the display has no Peel Volume representation "
                         "(image data shown in a render view with the PeelAway plugin)")
    if display.Representation != "Peel Volume":
        raise ValueError(f"the display is shown as {display.Representation!r}, not 'Peel Volume'")
    # The exposed property belongs to the Peel Volume representation itself.
    return prop.GetParent()


def _ray(view, x, y):
    """The world-space ray under display position (x, y): near and far points."""
    renderer = view.SMProxy.GetRenderer()
    ends = []
    for z in (0.0, 1.0):
        renderer.SetDisplayPoint(float(x), float(y), z)
        renderer.DisplayToWorld()
        w = renderer.GetWorldPoint()
        ends.append([w[i] / w[3] for i in range(3)])
    return ends


def PickPeelSurface(display, view, x, y):
    """The first visible surface of a Peel Volume display under display
    position (x, y) of view: (point, normal) in the volume's data
    coordinates, the normal outward and of unit length, or None where the
    ray misses the volume."""
    peel_volume = _peel_volume(display)
    near, far = _ray(view, x, y)
    helper = servermanager.CreateProxy("misc", "PeelSurfacePickHelper")
    if helper is None:
        raise RuntimeError("the PeelAway plugin is not loaded on the server")
    helper.GetProperty("Representation").SetProxy(0, peel_volume)
    helper.GetProperty("NearPoint").SetElements3(*near)
    helper.GetProperty("FarPoint").SetElements3(*far)
    helper.UpdateVTKObjects()
    helper.InvokeCommand("Update")
    helper.UpdatePropertyInformation()
    if helper.GetProperty("SurfacePicked").GetElement(0) != 1:
        return None
    point = [helper.GetProperty("SurfacePoint").GetElement(i) for i in range(3)]
    normal = [helper.GetProperty("Normal").GetElement(i) for i in range(3)]
    return point, normal


def PlacePeelOnSurface(display, view, x, y, peel=None):
    """Places peel (default the display's Peel) on the surface under display
    position (x, y) of view: its SurfacePoint and Normal become the pick's.
    Returns whether the ray hit; the peel is unchanged otherwise."""
    picked = PickPeelSurface(display, view, x, y)
    if picked is None:
        return False
    peel = display.Peel if peel is None else peel
    if peel is None:
        raise ValueError("the display has no Peel to place")
    peel.SurfacePoint, peel.Normal = picked
    return True
