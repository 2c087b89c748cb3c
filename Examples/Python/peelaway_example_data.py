"""Data for the PeelAway examples: a NIfTI volume or the embedded phantom.

Shared by RenderPeel.py and PeelViewer.py (import it from the examples'
folder, which Python puts first on sys.path when it runs a script there).
"""

import os

import peelaway
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOImage import vtkNIFTIImageReader


def read_volume(path):
    """A NIfTI volume, or a clear error."""
    if not os.path.isfile(path):
        raise SystemExit(f"error: input file not found: {path}")
    reader = vtkNIFTIImageReader()
    if not reader.CanReadFile(path):
        raise SystemExit(f"error: not a NIfTI file VTK can read: {path}")
    reader.SetFileName(path)
    # A damaged file (a truncated download, say) still has a valid header:
    # catch the reader's errors and report them as one line, not as VTK's
    # log with a pipeline dump.
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        """Keeps the reason of a VTK error message, without file and object."""
        lines = str(message or "").strip().splitlines()
        messages.append(lines[-1].split("): ", 1)[-1] if lines else "")

    reader.AddObserver(vtkCommand.ErrorEvent, on_error)
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)
    reader.Update()
    if reader.GetErrorCode() or messages:
        reason = next((m for m in messages if m), "read failed")
        raise SystemExit(f"error: could not read {path}: {reason}")
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if image.GetNumberOfPoints() == 0 or scalars is None:
        raise SystemExit(f"error: could not read a volume from {path}")
    if scalars.GetNumberOfComponents() != 1:
        raise SystemExit(f"error: {path} has {scalars.GetNumberOfComponents()} components; "
                         "the peel needs a scalar volume")
    return image


def load_volume(path, dimensions, prop):
    """The volume to peel: the NIfTI file at path (MRI preset), or with no
    path the phantom at dimensions^3 (phantom preset); the preset goes into
    the vtkVolumeProperty prop."""
    if path:
        image = read_volume(path)
        low, high = image.GetScalarRange()
        peelaway.vtkPeelTransferFunctionPresets.ApplyMRI(prop, low, high)
        return image
    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(dimensions, dimensions, dimensions)
    phantom.Update()
    peelaway.vtkPeelTransferFunctionPresets.ApplyPhantom(prop)
    return phantom.GetDensityOutput()
