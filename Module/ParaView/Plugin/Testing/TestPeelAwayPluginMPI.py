"""The Peel Deform filter on two MPI ranks: under
`mpiexec -n 2 pvbatch`, the phantom and the deformed phantom are computed
piece by piece (each rank its own sub-extent, the filter asking only for the
input its piece reads), each rank writes its piece (.pvti), and the pieces
read back equal the single-process
VTK build's (peelaway_reference.py) voxel for voxel. Each rank must have
computed part of it. The distributed result rendered with ParaView's volume
representation matches a baseline image (needs an X display: xvfb-run).

    mpiexec -n 2 pvbatch TestPeelAwayPluginMPI.py <PeelAway.so> <reference folder> \
        <output folder> <baseline PNG>

It prints "TestPeelAwayPluginMPI: passed" or "... FAILED" last.
"""

import os
import sys

import numpy

from paraview import servermanager
import paraview.simple as pvs
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPImageDataReader

import peelaway_plugin_scene as scene
from peelaway_plugin_helpers import png, render_view


def main(plugin, folder, output, baseline):
    pvs.LoadPlugin(plugin, remote=False, ns=globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    phantom = globals()["PeelPhantom"](Dimensions=scene.DIMENSIONS)
    deform = globals()["PeelDeform"](Input=phantom)
    for name, value in scene.PEEL.items():
        setattr(deform.Peel, name, value)
    deform.Peel.TemplateResolution = scene.TEMPLATE_RESOLUTION
    deform.ViewVector = scene.VIEW_VECTOR
    deform.EmptyValue = scene.EMPTY_VALUE
    # The rank that computed each point (ParaView 5.11: Process Id Scalars).
    process_ids = pvs.ProcessIdScalars
    ids = process_ids(Input=deform)
    ids.UpdatePipeline()
    # Each rank writes its piece; the pieces read back make the whole.
    pieces = f"{output}/deformed.pvti"
    pvs.SaveData(pieces, proxy=ids)
    whole = vtkXMLPImageDataReader()
    whole.SetFileName(pieces)
    whole.Update()
    gathered = whole.GetOutput()
    reader = vtkXMLImageDataReader()
    reader.SetFileName(f"{folder}/deformed.vti")
    reader.Update()
    expected = reader.GetOutput()
    failures = 0
    print(f"ranks: {ranks}; gathered {gathered.GetClassName()} extent {gathered.GetExtent()}")
    if tuple(gathered.GetExtent()) != tuple(expected.GetExtent()):
        print(f"FAILED: extent {gathered.GetExtent()} against {expected.GetExtent()}")
        return 1
    got = vtk_to_numpy(gathered.GetPointData().GetArray("Density"))
    want = vtk_to_numpy(expected.GetPointData().GetScalars())
    differing = int((got != want).sum())
    owners = vtk_to_numpy(gathered.GetPointData().GetArray("ProcessId"))
    counts = [int((owners == r).sum()) for r in range(max(ranks, 1))]
    print(f"{got.size} values, {differing} differ from the single-process VTK build's; "
          f"points per rank {counts}")
    if differing:
        print(f"FAILED: max difference {abs(got.astype(float) - want).max()}")
        failures += 1
    if ranks < 2 or min(counts) == 0:
        print("FAILED: the work was not split across two ranks")
        failures += 1
    failures += render(deform, baseline, output)
    return 1 if failures else 0


def render(deform, baseline, output):
    """The distributed result in ParaView's volume representation (both
    ranks render, IceT composites), against the baseline image: RMSE at
    most 0.5 (8-bit units) and at most 1% of the pixels differing, as
    PeelAway's VTK image tests. Returns the number of failures."""
    view = render_view([300, 300])
    display = pvs.Show(deform, view)
    display.Representation = "Volume"
    pvs.ColorBy(display, ("POINTS", "Density"))
    pvs.GetColorTransferFunction("Density").ApplyPreset("Cool to Warm", True)
    pvs.GetOpacityTransferFunction("Density").Points = [0, 0, 0.5, 0, 60, 0, 0.5, 0,
                                                         250, 0.8, 0.5, 0]
    view.CameraPosition = [55.0, -40.0, 70.0]
    view.CameraFocalPoint = [19.5, 17.5, 16.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    pvs.Render(view)
    image = f"{output}/TestPeelAwayPluginMPI.png"
    pvs.SaveScreenshot(image, view, ImageResolution=[300, 300])
    if not os.path.isfile(baseline):
        print(f"FAILED: no baseline {baseline}; the image is {image}")
        return 1
    got, want = png(image), png(baseline)
    if got.shape != want.shape:
        print(f"FAILED: the image is {got.shape}, the baseline {want.shape}")
        return 1
    delta = got.astype(float) - want
    rmse = float(numpy.sqrt((delta ** 2).mean()))
    differing = float((abs(delta).max(axis=-1) > 0).mean())
    print(f"volume rendering against the baseline: RMSE {rmse:.3f} (bound 0.5), "
          f"{100 * differing:.2f}% of the pixels differ (bound 1%)")
    if rmse > 0.5 or differing > 0.01:
        print(f"FAILED: the rendering differs from the baseline; the image is {image}")
        return 1
    return 0


if __name__ == "__main__":
    # No sys.exit: pvbatch must reach MPI's finalize on every rank. The
    # caller looks for the verdict line.
    print("TestPeelAwayPluginMPI: " +
          ("passed" if main(*sys.argv[1:5]) == 0 else "FAILED"))
