"""The Peel Volume representation of an image with a direction matrix (the
phantom turned 90 degrees about z, with an origin) draws the same world
object as the axis-aligned phantom placed by the representation's
Orientation and Position holding that direction and origin, peel open
(the peel given in the image's physical coordinates): RMSE <= 2 (8-bit
units). ParaView hands the image, direction included, to the mapper, which
folds the direction into the matrix it draws with. A control: the turned
image with the peel given along its index axes differs. Needs an X display.

    pvpython TestPeelVolumeRepresentationDirection.py <PeelAway.so> <output folder>
"""

import os
import sys

import numpy
import paraview.simple as pvs
import peelaway_plugin_scene as scene
from peelaway_plugin_helpers import png, render_view

SIZE = [300, 300]
ORIGIN = [5.0, -3.0, 2.0]


def turned(p):
    """R p for the direction R: 90 degrees about z."""
    return [-p[1], p[0], p[2]]


def draw(source, output, name, placed, peel_in_physical_space):
    view = render_view(SIZE)
    display = pvs.Show(source, view)
    display.Representation = "Peel Volume"
    pvs.ColorBy(display, ("POINTS", "Density"))
    pvs.GetOpacityTransferFunction("Density").Points = [0, 0, 0.5, 0, 60, 0, 0.5, 0,
                                                         250, 0.8, 0.5, 0]
    display.Shade = 1
    if placed:
        display.Orientation = [0.0, 0.0, 90.0]
        display.Position = ORIGIN
    for key, value in scene.PEEL.items():
        setattr(display.Peel, key, value)
    if peel_in_physical_space:
        point = turned(scene.PEEL["SurfacePoint"])
        display.Peel.SurfacePoint = [point[i] + ORIGIN[i] for i in range(3)]
        display.Peel.Normal = turned(scene.PEEL["Normal"])
    pvs.Render(view)
    view.CameraPosition = [30.0, 40.0, 70.0]
    view.CameraFocalPoint = [-12.5, 16.5, 24.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    path = os.path.join(output, name + ".png")
    pvs.Render(view)
    pvs.SaveScreenshot(path, view, ImageResolution=SIZE)
    pvs.Delete(display)
    pvs.Delete(view)
    return png(path).astype(float)


def main(plugin, output):
    os.makedirs(output, exist_ok=True)
    pvs.LoadPlugin(plugin, remote=False, ns=globals())
    phantom = globals()["PeelPhantom"](Dimensions=scene.DIMENSIONS)
    turn = pvs.ProgrammableFilter(Input=phantom)
    turn.OutputDataSetType = "vtkImageData"
    turn.Script = ("out = self.GetOutput()\n"
                   "out.ShallowCopy(self.GetInput())\n"
                   "out.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)\n"
                   f"out.SetOrigin({ORIGIN[0]}, {ORIGIN[1]}, {ORIGIN[2]})\n")
    direction = draw(turn, output, "direction", False, True)
    placed = draw(phantom, output, "placed", True, False)
    wrong = draw(turn, output, "peel-along-index-axes", False, False)
    rmse = float(numpy.sqrt(((direction - placed) ** 2).mean()))
    control = float(numpy.sqrt(((wrong - placed) ** 2).mean()))
    drawn = int((numpy.abs(direction - [25.5, 25.5, 38.25]).max(axis=-1) > 2).sum())
    print(f"direction image against the placed one: RMSE {rmse:.3f}; "
          f"{drawn} pixels drawn; control (peel along the index axes) RMSE {control:.2f}")
    if rmse <= 2.0 and control > 2.0 and drawn > 0.2 * SIZE[0] * SIZE[1]:
        print("TestPeelVolumeRepresentationDirection: passed")
        return 0
    print("FAILED: the direction image is not the placed one")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
