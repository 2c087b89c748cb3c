#!/usr/bin/env python3
"""Render a peeled volume offscreen to a PNG: the PeelAway main job.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Examples/Python/RenderPeel.py --output peel.png

With no --input it renders the embedded default data, the procedural
phantom of vtkPeelPhantomSource; --input takes a NIfTI volume (for example
Debian's mricron-data /usr/share/mricron/templates/ch2.nii.gz). The peel is
placed as a click at the centre of the image would place it: on the first
visible surface under that pixel, with the surface normal there, bending
away from the viewer. Needs an X display (Debian's VTK is built for X only):
run it under xvfb-run on a machine without one.
"""

import argparse
import os
import sys

import peelaway  # loads VTK's OpenGL rendering modules too
from peelaway_example_data import load_volume
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)


def place_peel_at_centre(renderer, window, volume, peel, depth_fraction, size_fraction):
    """Places the peel on the first visible surface under the image centre,
    in the volume's data coordinates (where its UserMatrix applies)."""
    picker = peelaway.vtkPeelPicker()
    picker.SetVolumeOpacityIsovalue(0.3)
    picker.PickFromListOn()
    picker.AddPickList(volume)
    width, height = window.GetSize()
    if not picker.Pick(width / 2.0, height / 2.0, 0.0, renderer):
        return False
    point, normal = [0.0] * 3, [0.0] * 3
    if not picker.GetPickInDataCoordinates(point, normal):
        return False
    to_data = vtkMatrix4x4()
    vtkMatrix4x4.Invert(volume.GetMatrix(), to_data)
    eye = to_data.MultiplyPoint(renderer.GetActiveCamera().GetPosition() + (1.0,))
    eye = [e / eye[3] for e in eye[:3]]
    # The normal must point out of the material, toward the viewer's side.
    if sum(n * (e - p) for n, e, p in zip(normal, eye, point)) < 0:
        normal = [-n for n in normal]
    bounds = volume.GetMapper().GetInput().GetBounds()
    half = min(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]) / 2.0
    peel.SetSurfacePoint(point)
    peel.SetNormal(normal)
    peel.SetHalfExtents(0.6 * size_fraction * half, 0.5 * size_fraction * half,
                        0.6 * size_fraction * half)
    peel.SetDepth(depth_fraction * half)
    return True


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input", help="NIfTI volume (default: the built-in phantom)")
    parser.add_argument("--output", default="peelaway.png", help="PNG to write")
    parser.add_argument("--size", type=int, nargs=2, default=(512, 512), metavar=("W", "H"))
    parser.add_argument("--dimensions", type=int, default=128,
                        help="phantom voxels per axis (default 128)")
    parser.add_argument("--angle", type=float, default=110.0, help="peel angle in degrees")
    parser.add_argument("--depth", type=float, default=0.4,
                        help="cut depth as a fraction of the volume's half size")
    parser.add_argument("--peel-size", type=float, default=1.0,
                        help="scale of the thesis's half extents (0.6, 0.5, 0.6)")
    parser.add_argument("--no-peel", action="store_true", help="render without the peel")
    parser.add_argument("--binary-regions", action="store_true",
                        help="the thesis's binary region mask (cut surfaces step at "
                             "template texels) instead of smooth regions")
    parser.add_argument("--analytic", action="store_true",
                        help="sample the rigid peel's exact inverse (no template texture)")
    parser.add_argument("--azimuth", type=float, default=25.0, help="camera azimuth, degrees")
    parser.add_argument("--elevation", type=float, default=30.0, help="camera elevation, degrees")
    args = parser.parse_args(argv)

    prop = vtkVolumeProperty()
    volume_data, placement = load_volume(args.input, args.dimensions, prop)

    mapper = peelaway.vtkPeelVolumeMapper()
    mapper.SetInputData(volume_data)
    mapper.SetAutoAdjustSampleDistances(0)
    spacing = volume_data.GetSpacing()
    mapper.SetSampleDistance(0.5 * min(spacing))
    mapper.SetSmoothRegions(not args.binary_regions)
    if args.analytic:
        mapper.SetSamplingModeToAnalytic()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    if placement is not None:
        volume.SetUserMatrix(placement)  # the scanner's space, as 3D Slicer shows it

    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0.1, 0.1, 0.15)
    camera = renderer.GetActiveCamera()
    center = volume.GetCenter()
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0], center[1] - 1.0, center[2])
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Azimuth(args.azimuth)
    camera.Elevation(args.elevation)
    camera.OrthogonalizeViewUp()
    camera.Zoom(1.3)
    renderer.ResetCameraClippingRange()

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*args.size)
    window.AddRenderer(renderer)
    window.Render()

    if not args.no_peel:
        peel = peelaway.vtkPeel()
        peel.SetAngle(args.angle)
        if place_peel_at_centre(renderer, window, volume, peel, args.depth, args.peel_size):
            mapper.SetPeel(peel)
            window.Render()
        else:
            print("warning: no surface under the image centre; rendering without a peel",
                  file=sys.stderr)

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
