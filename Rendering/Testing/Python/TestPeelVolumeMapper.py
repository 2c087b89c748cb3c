"""vtkPeelVolumeMapper from Python: a peeled phantom renders offscreen, the
peel opens the surface, animating it keeps the shader, and the peel matrix
is the one used by the render."""

import math

from vtkmodules.test import Testing
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import (
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

import peelaway


def grab(window):
    window.Render()
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    return vtk_to_numpy(w2i.GetOutput().GetPointData().GetScalars()).astype(float)


class TestPeelVolumeMapper(Testing.vtkTest):
    def testPeel(self):
        phantom = peelaway.vtkPeelPhantomSource()
        phantom.SetDimensions(48, 48, 48)
        phantom.Update()
        center, axes = [0.0] * 3, [0.0] * 3
        phantom.GetOuterEllipsoid(center, axes)

        peel = peelaway.vtkPeel()
        peel.SetSurfacePoint(center[0], center[1], center[2] + axes[2])
        peel.SetNormal(0, 0, 1)
        peel.SetHalfExtents(12, 10, 12)
        peel.SetDepth(10)
        peel.SetAngle(100)

        prop = vtkVolumeProperty()
        peelaway.vtkPeelTransferFunctionPresets.ApplyPhantom(prop)
        mapper = peelaway.vtkPeelVolumeMapper()
        mapper.SetInputConnection(phantom.GetOutputPort(0))
        self.assertTrue(mapper.IsA("vtkOpenGLGPUVolumeRayCastMapper"))
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        renderer = vtkRenderer()
        renderer.AddVolume(volume)
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(128, 128)
        window.AddRenderer(renderer)
        camera = renderer.GetActiveCamera()
        camera.SetFocalPoint(center)
        camera.SetPosition(center[0], center[1] - 100, center[2] + 100)
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCamera()

        plain = grab(window)
        mapper.SetPeel(peel)
        peeled = grab(window)
        changed = (abs(peeled - plain).max(axis=1) > 8).mean()
        self.assertGreater(changed, 0.02, "the peel opens the surface")

        matrix = peel.GetTemplateMatrix()
        elements = [matrix.GetElement(r, c) for r in range(4) for c in range(4)]
        self.assertTrue(all(math.isfinite(e) for e in elements))
        # The flap folds away: x points toward the eye (here -y and +z).
        self.assertLess(matrix.GetElement(1, 0), 0.0)

        builds = mapper.GetNumberOfShaderBuilds()
        for angle in (20, 60, 140, 180):
            peel.SetAngle(angle)
            window.Render()
        self.assertEqual(mapper.GetNumberOfShaderBuilds(), builds)


if __name__ == "__main__":
    Testing.main([(TestPeelVolumeMapper, "test")])
