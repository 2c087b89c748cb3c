#!/usr/bin/env python3
"""Render a volume offscreen to a PNG: the PeelAway main job.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/RenderPeel.py --output peel.png

With no --input it renders the embedded default data, the procedural
phantom of vtkPeelPhantomSource. Needs an X display (Debian's VTK is built
for X only): run it under xvfb-run on a machine without one.
"""

import argparse
import os
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factory overrides)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkNIFTIImageReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import peelaway


def phantom_transfer_functions():
    """Colour and opacity that show the phantom's skin as a surface."""
    color = vtkColorTransferFunction()
    for value, rgb in [(0, (0, 0, 0)), (70, (0.9, 0.8, 0.3)), (90, (0.6, 0.6, 0.6)),
                       (120, (0.8, 0.25, 0.2)), (180, (0.95, 0.7, 0.6)),
                       (200, (0.2, 0.8, 0.3)), (250, (1.0, 1.0, 0.95))]:
        color.AddRGBPoint(value, *rgb)
    opacity = vtkPiecewiseFunction()
    for value, alpha in [(0, 0.0), (40, 0.0), (70, 0.02), (90, 0.01), (120, 0.15),
                         (170, 0.6), (200, 0.9), (250, 0.95), (255, 0.95)]:
        opacity.AddPoint(value, alpha)
    return color, opacity


def read_volume(path):
    if not os.path.exists(path):
        raise SystemExit(f"error: input file not found: {path}")
    reader = vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0 or image.GetPointData().GetScalars() is None:
        raise SystemExit(f"error: could not read a volume from {path}")
    return image


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input", help="NIfTI volume (default: the built-in phantom)")
    parser.add_argument("--output", default="peelaway.png", help="PNG to write")
    parser.add_argument("--size", type=int, nargs=2, default=(512, 512), metavar=("W", "H"))
    parser.add_argument("--dimensions", type=int, default=128,
                        help="phantom voxels per axis (default 128)")
    args = parser.parse_args(argv)

    if args.input:
        volume_data = read_volume(args.input)
        low, high = volume_data.GetScalarRange()
        color, opacity = phantom_transfer_functions()
        scale = (high - low) / 255.0 if high > low else 1.0
        if scale != 1.0 or low != 0.0:
            # Stretch the phantom preset over the input's range.
            color = vtkColorTransferFunction()
            opacity = vtkPiecewiseFunction()
            base_color, base_opacity = phantom_transfer_functions()
            for i in range(base_color.GetSize()):
                node = [0.0] * 6
                base_color.GetNodeValue(i, node)
                color.AddRGBPoint(low + node[0] * scale, *node[1:4])
            for i in range(base_opacity.GetSize()):
                node = [0.0] * 4
                base_opacity.GetNodeValue(i, node)
                opacity.AddPoint(low + node[0] * scale, node[1])
    else:
        phantom = peelaway.vtkPeelPhantomSource()
        phantom.SetDimensions(args.dimensions, args.dimensions, args.dimensions)
        phantom.Update()
        volume_data = phantom.GetDensityOutput()
        color, opacity = phantom_transfer_functions()

    mapper = vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetInputData(volume_data)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0.1, 0.1, 0.15)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    camera.Azimuth(30)
    camera.Elevation(20)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*args.size)
    window.AddRenderer(renderer)
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.abspath(args.output))
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(f"wrote {os.path.abspath(args.output)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
