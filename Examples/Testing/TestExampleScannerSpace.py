"""The examples place a NIfTI volume in its scanner space: a phantom
written with a turned, a mirrored (determinant -1) and an oblique sform,
read back as the examples read it (peelaway_example_data.read_volume: the
image and its sform, which the examples give the volume as its UserMatrix),
renders and peels as the same world object as the phantom given the sform's
rotation as its direction matrix and its translation as its origin: RMSE
<= 2 (8-bit units) before and after a click at one pixel, the click placed
in both at the same world point (to the file's single precision). The
image without its sform, as the examples drew it before, must differ.

    TestExampleScannerSpace.py <Examples/Python folder> <scratch folder>
"""

import math
import os
import sys

import peelaway
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkIOImage import vtkNIFTIImageWriter
from vtkmodules.vtkRenderingCore import (
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)


def rotation(axis, radians):
    """Rows of the rotation about axis by radians."""
    n = math.sqrt(sum(a * a for a in axis))
    x, y, z = (a / n for a in axis)
    c, s, t = math.cos(radians), math.sin(radians), 1.0 - math.cos(radians)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def times(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def sform(rows, origin):
    matrix = vtkMatrix4x4()
    for r in range(3):
        for c in range(3):
            matrix.SetElement(r, c, rows[r][c])
        matrix.SetElement(r, 3, origin[r])
    return matrix


class View:
    """An image drawn by a peel mapper, with a representation to click with."""

    def __init__(self, image, user_matrix):
        self.mapper = peelaway.vtkPeelVolumeMapper()
        self.mapper.SetInputData(image)
        self.mapper.SetAutoAdjustSampleDistances(0)
        self.mapper.SetSampleDistance(0.5)
        self.peel = peelaway.vtkPeel()
        self.peel.SetAngle(120.0)
        self.mapper.SetPeel(self.peel)
        self.mapper.PeelEnabledOff()
        prop = vtkVolumeProperty()
        peelaway.vtkPeelTransferFunctionPresets.ApplyPhantom(prop)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        if user_matrix is not None:
            self.volume.SetUserMatrix(user_matrix)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(200, 200)
        self.window.AddRenderer(self.renderer)
        self.representation = peelaway.vtkPeelRepresentation()
        self.representation.SetPeel(self.peel)
        self.representation.SetVolume(self.volume)
        self.representation.SetRenderer(self.renderer)

    def look_from(self, other=None):
        camera = self.renderer.GetActiveCamera()
        if other is not None:
            camera.DeepCopy(other.renderer.GetActiveCamera())
        else:
            centre = self.volume.GetCenter()
            camera.SetFocalPoint(centre)
            camera.SetPosition(centre[0], centre[1] - 1.0, centre[2])
            camera.SetViewUp(0, 0, 1)
            self.renderer.ResetCamera()
            camera.Azimuth(30.0)
            camera.Elevation(25.0)
            camera.OrthogonalizeViewUp()
            camera.Zoom(1.25)
        self.renderer.ResetCameraClippingRange()

    def grab(self):
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.ReadFrontBufferOff()
        grab.SetInputBufferTypeToRGB()
        grab.Update()
        scalars = grab.GetOutput().GetPointData().GetScalars()
        return [scalars.GetValue(i) for i in range(scalars.GetNumberOfValues())]

    def world_surface_point(self):
        p = self.peel.GetSurfacePoint()
        w = self.volume.GetMatrix().MultiplyPoint((p[0], p[1], p[2], 1.0))
        return [w[i] / w[3] for i in range(3)]


def rmse(a, b):
    return math.sqrt(sum((x - y) * (x - y) for x, y in zip(a, b)) / len(a))


def main(examples, scratch):
    sys.path.insert(0, examples)
    from peelaway_example_data import read_volume

    os.makedirs(scratch, exist_ok=True)
    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(40, 40, 40)
    phantom.SetSpacing(1.0, 1.2, 0.9)
    phantom.Update()
    density = phantom.GetDensityOutput()
    origin = (-30.0, 12.0, 40.0)
    cases = {
        "turned": rotation((0, 0, 1), 0.5 * math.pi),
        "mirrored": [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "oblique": times(rotation((1, 2, 3), 0.7), [[1.0, 0, 0], [0, -1.0, 0], [0, 0, 1.0]]),
    }
    failures = 0
    for name, rows in cases.items():
        path = os.path.join(scratch, f"{name}.nii")
        writer = vtkNIFTIImageWriter()
        writer.SetInputData(density)
        writer.SetFileName(path)
        writer.SetSFormMatrix(sform(rows, origin))
        writer.Write()
        image, placement = read_volume(path)
        if placement is None:
            print(f"FAILED: {name}: the example found no sform")
            failures += 1
            continue
        # The same object, placed by a direction matrix and an origin.
        reference = vtkImageData()
        reference.ShallowCopy(density)
        reference.SetOrigin(origin)
        reference.SetDirectionMatrix([v for row in rows for v in row])
        loaded, placed = View(image, placement), View(reference, None)
        loaded.look_from()
        placed.look_from(loaded)
        reference_before = placed.grab()
        before = rmse(loaded.grab(), reference_before)
        # The control: the file's image without its sform is elsewhere.
        unplaced = View(image, None)
        unplaced.look_from(loaded)
        control = rmse(unplaced.grab(), reference_before)
        clicked = [view.representation.PlaceAtDisplayPosition(108, 104) for view in (loaded, placed)]
        apart = math.dist(loaded.world_surface_point(), placed.world_surface_point())
        for view in (loaded, placed):
            view.peel.SetHalfExtents(8.0, 7.0, 8.0)
            view.peel.SetDepth(5.0)
            view.mapper.PeelEnabledOn()
        after_loaded = loaded.grab()
        after = rmse(after_loaded, placed.grab())
        print(f"{name}: RMSE {before:.3f} before the click, {after:.3f} after; clicks placed "
              f"{clicked}, {apart:.2e} apart; without the sform RMSE {control:.1f}")
        # The file holds the sform in single precision: world points agree
        # to its rounding.
        if not (before <= 2.0 and after <= 2.0 and all(clicked) and apart < 1e-4
                and control > 2.0):
            print(f"FAILED: {name}: the scanner-space volume is not the direction-matrix one")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
