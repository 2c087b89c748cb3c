"""Checks of a Peel Volume surface pick (peelaway_paraview), shared by the
pvpython, pvbatch and pvserver test and the GUI test: the picked point lies
on the ray under the pixel, on the first visible surface (where the opacity
along the ray first reaches vtkVolumePicker's isovalue), with its normal
facing the camera, and a pick in an opening goes through it, as the view
shows it."""

import numpy
from paraview import servermanager

ISOVALUE = 0.05   # vtkVolumePicker's VolumeOpacityIsovalue


def display_position(view, point):
    """Where a world point falls in the view, display coordinates."""
    renderer = view.SMProxy.GetRenderer()
    renderer.SetWorldPoint(point[0], point[1], point[2], 1.0)
    renderer.WorldToDisplay()
    return renderer.GetDisplayPoint()[:2]


def camera_position(view):
    return numpy.array(view.GetActiveCamera().GetPosition())


class Volume:
    """The picked image on the client, sampled trilinearly, and its opacity
    through the display's scalar opacity function."""

    def __init__(self, source, array, opacity_points):
        image = servermanager.Fetch(source)
        self.origin = numpy.array(image.GetOrigin())
        self.spacing = numpy.array(image.GetSpacing())
        nx, ny, nz = image.GetDimensions()
        scalars = image.GetPointData().GetArray(array)
        values = numpy.array([scalars.GetTuple1(i) for i in range(scalars.GetNumberOfTuples())])
        self.values = values.reshape(nz, ny, nx)
        points = numpy.array(opacity_points, dtype=float).reshape(-1, 4)
        self.xs, self.ys = points[:, 0], points[:, 1]

    def density(self, point):
        p = (numpy.asarray(point, dtype=float) - self.origin) / self.spacing
        shape = numpy.array(self.values.shape[::-1]) - 1
        p = numpy.clip(p, 0.0, shape)
        i = numpy.minimum(numpy.floor(p).astype(int), shape - 1)
        f = p - i
        total = 0.0
        for dz in (0, 1):
            for dy in (0, 1):
                for dx in (0, 1):
                    w = ((f[0] if dx else 1 - f[0]) * (f[1] if dy else 1 - f[1]) *
                         (f[2] if dz else 1 - f[2]))
                    total += w * self.values[i[2] + dz, i[1] + dy, i[0] + dx]
        return total

    def opacity(self, point):
        return float(numpy.interp(self.density(point), self.xs, self.ys))

    def gradient(self, point, h=0.5):
        point = numpy.asarray(point, dtype=float)
        return numpy.array([(self.density(point + h * e) - self.density(point - h * e)) / (2 * h)
                            for e in numpy.eye(3)])


def check_surface(view, volume, picked, x, y, label, check, say=print, step=0.5):
    """The pick at display (x, y) is on the ray, at the first visible surface
    of the unpeeled volume (opacity below the isovalue a step before the
    point toward the camera, at or above it a step after), its normal facing
    the camera and along the density's downhill gradient."""
    if not check(picked is not None, f"{label}: the pick hits the volume"):
        return
    point, normal = numpy.array(picked[0]), numpy.array(picked[1])
    px, py = display_position(view, point)
    off = float(numpy.hypot(px - x, py - y))
    toward = camera_position(view) - point
    toward /= numpy.linalg.norm(toward)
    before, after = volume.opacity(point + step * toward), volume.opacity(point - step * toward)
    down = -volume.gradient(point)
    cosine = float(normal @ down / max(numpy.linalg.norm(down), 1e-12))
    say(f"{label}: point {numpy.round(point, 3).tolist()}, {off:.3f} px from the pixel; "
          f"opacity {before:.3f} a half unit before it, {after:.3f} after; "
          f"normal . camera {float(normal @ toward):.3f}, . downhill gradient {cosine:.3f}")
    check(off < 0.5, f"{label}: the point lies on the ray under the pixel")
    check(before < ISOVALUE <= after, f"{label}: the point is the first visible surface")
    check(normal @ toward > 0.0 and cosine > 0.9,
          f"{label}: the normal faces the camera, out of the material")
