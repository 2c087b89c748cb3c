#!/usr/bin/env python3
"""Render the automatic peel that reveals an atlas region of Colin27 to a PNG.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Examples/Python/RenderFeaturePeel.py --label Precentral_L --output precentral.png

Loads the Colin27 head MRI and a label atlas on its grid (Debian's
mricron-data: /usr/share/mricron/templates/ch2.nii.gz and aal.nii.gz or
brodmann.nii.gz), takes a label by name (from the atlas's .txt table, e.g.
Thalamus_L) or number, and lets vtkPeelFeaturePlacement place the peel that
reveals it from the given view (presentation mode: thesis §3.2.2). The
region is drawn in opaque green and the peel is aligned with it, so the
region itself is not cut. --list prints the atlas's labels.
"""

import argparse
import os
import sys

import numpy
import peelaway  # loads VTK's OpenGL rendering modules too
from peelaway_example_data import read_volume, same_placement
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)

TEMPLATES = "/usr/share/mricron/templates"
FEATURE_MARK = 400.0


def read_label_names(atlas_path):
    """{name: number} from the atlas's "number name code" table, if any."""
    table = os.path.splitext(atlas_path[:-3] if atlas_path.endswith(".gz") else atlas_path)[0]
    names = {}
    for candidate in (table + ".nii.txt", table + ".txt"):
        if os.path.isfile(candidate):
            with open(candidate, encoding="utf-8", errors="replace") as f:
                for line in f:
                    parts = line.split()
                    if len(parts) >= 2 and parts[0].isdigit():
                        names[parts[1]] = int(parts[0])
            break
    return names


def resolve_label(text, names):
    """A label number from a number or a name of the table."""
    if text.lstrip("-").isdigit():
        return int(text)
    if text in names:
        return names[text]
    matches = [n for n in names if n.lower() == text.lower()]
    if len(matches) == 1:
        return names[matches[0]]
    raise SystemExit(f"error: unknown label {text!r} (use --list to see the atlas's labels)")


def marked_volume(image, labels, label):
    """The MRI mapped to [0, 255] with the region's voxels at FEATURE_MARK."""
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(numpy.float32)
    low, high = float(values.min()), float(values.max())
    values = (values - low) * (255.0 / (high - low) if high > low else 0.0)
    values[vtk_to_numpy(labels.GetPointData().GetScalars()) == label] = FEATURE_MARK
    marked = vtkImageData()
    marked.CopyStructure(image)
    array = numpy_to_vtk(values, deep=True)
    array.SetName("Marked")
    marked.GetPointData().SetScalars(array)
    return marked


def marked_property():
    """The MRI preset on [0, 255]; the region opaque green, nothing between."""
    prop = vtkVolumeProperty()
    peelaway.vtkPeelTransferFunctionPresets.ApplyMRI(prop, 0.0, 255.0)
    color = vtkColorTransferFunction()
    color.DeepCopy(prop.GetRGBTransferFunction(0))
    opacity = vtkPiecewiseFunction()
    opacity.DeepCopy(prop.GetScalarOpacity(0))
    color.AddRGBPoint(256.0, 0.1, 0.9, 0.2)
    color.AddRGBPoint(FEATURE_MARK, 0.1, 0.9, 0.2)
    opacity.AddPoint(256.0, 0.0)
    opacity.AddPoint(299.0, 0.0)
    opacity.AddPoint(300.0, 1.0)
    opacity.AddPoint(FEATURE_MARK, 1.0)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    return prop


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--volume", default=os.path.join(TEMPLATES, "ch2.nii.gz"),
                        help="the head MRI (default: Colin27 ch2.nii.gz)")
    parser.add_argument("--atlas", default=os.path.join(TEMPLATES, "aal.nii.gz"),
                        help="label image on the MRI's grid (default: AAL)")
    parser.add_argument("--label", default="Precentral_L", help="label name or number")
    parser.add_argument("--list", action="store_true", help="print the atlas's labels and exit")
    parser.add_argument("--output", default="feature_peel.png", help="PNG to write")
    parser.add_argument("--size", type=int, nargs=2, default=(512, 512), metavar=("W", "H"))
    parser.add_argument("--azimuth", type=float, default=-90.0, help="camera azimuth, degrees")
    parser.add_argument("--elevation", type=float, default=20.0, help="camera elevation, degrees")
    parser.add_argument("--angle", type=float, default=120.0, help="peel angle in degrees")
    parser.add_argument("--surface", type=float, default=40.0,
                        help="MRI value that marks the head's outer surface")
    parser.add_argument("--distance-centre", action="store_true",
                        help="centre the opening on the region's distance-transform centre")
    parser.add_argument("--axis-aligned", action="store_true",
                        help="do not align the peel with the region (the region is cut too)")
    args = parser.parse_args(argv)

    for what, path in (("atlas", args.atlas), ("volume", args.volume)):
        if not os.path.isfile(path):
            raise SystemExit(f"error: {what} file not found: {path}")
    names = read_label_names(args.atlas)
    if args.list:
        for name, number in sorted(names.items(), key=lambda item: item[1]):
            print(number, name)
        return 0
    label = resolve_label(args.label, names)
    image, placement = read_volume(args.volume)
    labels, label_placement = read_volume(args.atlas)
    check = peelaway.vtkPeelFeatureField()
    check.SetMask(labels)
    check.SetLabel(label)
    problem = check.Check(image)
    if problem:
        raise SystemExit(f"error: {problem}")
    if not same_placement(placement, label_placement):
        raise SystemExit(f"error: {args.atlas} lies on another grid in scanner space than "
                         f"{args.volume} (their sforms differ); resample the atlas onto the "
                         "volume's grid")

    marked = marked_volume(image, labels, label)
    peel = peelaway.vtkPeel()
    peel.SetAngle(args.angle)
    mapper = peelaway.vtkPeelVolumeMapper()
    mapper.SetInputData(marked)
    mapper.SetPeel(peel)
    mapper.SetFeatureMask(labels)
    mapper.SetFeatureLabel(label)
    if not args.axis_aligned:
        mapper.SetAlignmentToFeature()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(marked_property())
    if placement is not None:
        volume.SetUserMatrix(placement)  # the scanner's space, as 3D Slicer shows it

    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.15)
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*args.size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    centre = volume.GetCenter()
    camera.SetFocalPoint(centre)
    camera.SetPosition(centre[0], centre[1] - 1.0, centre[2])
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.Azimuth(args.azimuth)
    camera.Elevation(args.elevation)
    camera.OrthogonalizeViewUp()
    mapper.PeelEnabledOff()  # frame the head, not the peel's reach
    renderer.ResetCamera()
    mapper.PeelEnabledOn()
    camera.Zoom(1.2)

    placement = peelaway.vtkPeelFeaturePlacement()
    placement.SetFeatureMask(labels)
    placement.SetFeatureLabel(label)
    placement.SetSurfaceImage(image)
    placement.SetSurfaceValue(args.surface)
    placement.SetPeel(peel)
    placement.SetRenderer(renderer)
    placement.SetProp(volume)
    if args.distance_centre:
        placement.SetCenterModeToDistanceTransform()
    if not placement.Update():
        raise SystemExit(f"error: could not place a peel for label {label} from this view")
    renderer.ResetCameraClippingRange()
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(f"label {label}: placed in {1e3 * placement.GetLastPlacementTime():.1f} ms "
          f"({placement.GetNumberOfFeatureHits()} of {placement.GetNumberOfRays()} rays hit); "
          f"wrote {os.path.abspath(args.output)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
