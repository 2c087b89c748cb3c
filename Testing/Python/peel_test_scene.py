"""The scene PeelAway's Python tests share: a source's volume drawn by a
vtkPeelVolumeMapper with the phantom's transfer functions, in a window.

Tests import it after putting this folder on sys.path:

    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "Testing",
                                    "Python"))
    from peel_test_scene import peel_pipeline
"""

import peelaway
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty


def peel_pipeline(source, size, offscreen=True):
    """(mapper, volume, renderer, window): source's first output drawn by a
    vtkPeelVolumeMapper with the phantom preset, in a size x size window."""
    prop = vtkVolumeProperty()
    peelaway.vtkPeelTransferFunctionPresets.ApplyPhantom(prop)
    mapper = peelaway.vtkPeelVolumeMapper()
    mapper.SetInputConnection(source.GetOutputPort(0))
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    if offscreen:
        window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    return mapper, volume, renderer, window
