"""vtkPeelRepresentation and vtkPeelPicker on bad or partial input.

Nothing may crash and nothing may be lost: placing without a renderer or a
volume fails with an error and leaves the peel as it was; a null peel is
refused; out-of-range settings are clamped; a pick through the stock mapper,
or through a peel mapper with the peel off, follows vtkVolumePicker's rules
(PeelPicked false), and one through an active peel uses the peel's
(PeelPicked true); a click beside the volume hits nothing and changes
nothing.
"""

import sys

import peelaway
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume, vtkVolumeProperty
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper


class ErrorCounter:
    """Counts the ErrorEvents an object fires (and keeps them off stderr)."""

    def __init__(self, obj):
        self.count = 0
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event):
        self.count += 1


def main():
    failures = []

    def check(condition, what):
        if not condition:
            failures.append(what)
            print("FAILED:", what)

    rep = peelaway.vtkPeelRepresentation()
    errors = ErrorCounter(rep)
    peel = rep.GetPeel()
    before = peel.GetSurfacePoint()
    check(not rep.PlaceAtDisplayPosition(10, 10), "no renderer, no volume: no placement")
    check(errors.count == 1, "placing without a renderer and a volume is an error")
    check(peel.GetSurfacePoint() == before, "the peel is unchanged")
    rep.SetPeel(None)
    check(errors.count == 2 and rep.GetPeel() is peel, "a null peel is refused")
    rep.SetPickOpacityThreshold(5.0)
    check(rep.GetPickOpacityThreshold() == 1.0, "the pick threshold is clamped to 1")
    rep.SetPickOpacityThreshold(-1.0)
    check(rep.GetPickOpacityThreshold() == 0.0, "the pick threshold is clamped to 0")
    rep.SetPickOpacityThreshold(0.05)

    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(40, 40, 40)
    phantom.Update()
    prop = vtkVolumeProperty()
    peelaway.vtkPeelTransferFunctionPresets.ApplyPhantom(prop)
    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(120, 120)
    window.AddRenderer(renderer)

    def scene(mapper):
        mapper.SetInputConnection(phantom.GetOutputPort(0))
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        renderer.RemoveAllViewProps()
        renderer.AddVolume(volume)
        renderer.ResetCamera()
        window.Render()
        return volume

    picker = peelaway.vtkPeelPicker()
    scene(vtkOpenGLGPUVolumeRayCastMapper())
    check(picker.Pick(60, 60, 0, renderer) and not picker.GetPeelPicked(),
          "the stock mapper is picked as vtkVolumePicker picks")
    stock_position = picker.GetPickPosition()

    mapper = peelaway.vtkPeelVolumeMapper()
    mapper.SetPeel(peel)
    mapper.PeelEnabledOff()
    volume = scene(mapper)
    check(picker.Pick(60, 60, 0, renderer) and not picker.GetPeelPicked(),
          "a peel mapper with the peel off is picked as vtkVolumePicker picks")
    check(max(abs(a - b) for a, b in zip(picker.GetPickPosition(), stock_position)) < 1e-9,
          "the same position as through the stock mapper")

    rep.SetVolume(volume)
    rep.SetRenderer(renderer)
    check(rep.PlaceAtDisplayPosition(60, 60), "a click at the centre hits the phantom")
    mapper.PeelEnabledOn()
    peel.SetAngle(120)
    window.Render()
    check(picker.Pick(60, 60, 0, renderer) and picker.GetPeelPicked(),
          "an active peel is picked through its rules")
    placed = peel.GetSurfacePoint()
    check(not rep.PlaceAtDisplayPosition(1, 1), "a click beside the volume hits nothing")
    check(peel.GetSurfacePoint() == placed, "and changes nothing")
    check(errors.count == 2, "no further errors")

    # Bounds that are inverted or not finite: refused, the peel and the
    # camera as they were (such a box once left the camera NaN).
    kept = (peel.GetSurfacePoint(), peel.GetHalfExtents(), peel.GetDepth())
    for bad in ((10, 0, 10, 0, 10, 0), (0, 1, 0, float("nan"), 0, 1), (0, float("inf"), 0, 1, 0, 1)):
        rep.PlaceWidget(bad)
        check((peel.GetSurfacePoint(), peel.GetHalfExtents(), peel.GetDepth()) == kept,
              "PlaceWidget%s leaves the peel as it was" % (bad,))
    check(errors.count == 5, "each bad box is an error (%d)" % (errors.count - 2))
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    check(all(v == v and abs(v) < 1e300 for v in camera.GetPosition() + camera.GetClippingRange()),
          "the camera is finite after a reset")

    print("checks failed:", len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
