"""Data for the PeelAway examples: a NIfTI volume or the embedded phantom.

Shared by RenderPeel.py and PeelViewer.py (import it from the examples'
folder, which Python puts first on sys.path when it runs a script there).
"""

import os

import peelaway
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkIOImage import vtkNIFTIImageReader


def scanner_matrix(reader):
    """The NIfTI file's sform (or, without one, its qform) as a 4x4 matrix
    from the image's data coordinates to the scanner's, for the volume's
    UserMatrix, as 3D Slicer places the file; None where the file has
    neither (its data coordinates are then all there is)."""
    header = reader.GetNIFTIHeader()
    for code, matrix in ((header.GetSFormCode(), reader.GetSFormMatrix()),
                         (header.GetQFormCode(), reader.GetQFormMatrix())):
        if code > 0 and matrix is not None:
            placed = vtkMatrix4x4()
            placed.DeepCopy(matrix)
            return placed
    return None


def same_placement(a, b, tolerance=1e-6):
    """Whether two scanner_matrix results place a grid at the same place
    (None is the identity)."""
    def element(matrix, row, column):
        return matrix.GetElement(row, column) if matrix is not None else float(row == column)
    return all(abs(element(a, r, c) - element(b, r, c)) <= tolerance * (1.0 + abs(element(a, r, c)))
               for r in range(4) for c in range(4))


def read_volume(path):
    """A NIfTI volume and its scanner_matrix, or a clear error."""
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
                         "the examples' presets draw a scalar volume")
    return image, scanner_matrix(reader)


def load_volume(path, dimensions, prop):
    """The volume to peel and the matrix that places it (None for none): the
    NIfTI file at path (MRI preset) in its scanner space, or with no path
    the phantom at dimensions^3 (phantom preset); the preset goes into the
    vtkVolumeProperty prop."""
    if path:
        image, matrix = read_volume(path)
        low, high = image.GetScalarRange()
        peelaway.vtkPeelTransferFunctionPresets.ApplyMRI(prop, low, high)
        return image, matrix
    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(dimensions, dimensions, dimensions)
    phantom.Update()
    peelaway.vtkPeelTransferFunctionPresets.ApplyPhantom(prop)
    return phantom.GetDensityOutput(), None
