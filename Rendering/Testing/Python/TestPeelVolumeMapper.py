"""vtkPeelVolumeMapper from Python: a peeled phantom renders offscreen, the
peel opens the surface, animating it keeps the shader, and the peel matrix
is the one used by the render; several peels (AddPeel, GetPeel(i),
RemovePeel) on the mapper and the filter."""

import math
import os
import sys

from vtkmodules.test import Testing
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper  # noqa: F401 (GL factory)

import peelaway

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "Testing", "Python"))
from peel_test_scene import peel_pipeline  # noqa: E402 (after the path)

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
        original = vtk_to_numpy(phantom.GetDensityOutput().GetPointData().GetScalars()).copy()
        center, axes = [0.0] * 3, [0.0] * 3
        phantom.GetOuterEllipsoid(center, axes)

        peel = peelaway.vtkPeel()
        peel.SetSurfacePoint(center[0], center[1], center[2] + axes[2])
        peel.SetNormal(0, 0, 1)
        peel.SetHalfExtents(12, 10, 12)
        peel.SetDepth(10)
        peel.SetAngle(100)

        mapper, volume, renderer, window = peel_pipeline(phantom, 128)
        self.assertTrue(mapper.IsA("vtkOpenGLGPUVolumeRayCastMapper"))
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

        # A moved and turned volume: the orientation follows the eye in the
        # volume's data space (through the inverse prop matrix).
        volume.SetOrientation(0, 0, 90)
        volume.SetPosition(30, -20, 5)
        window.Render()
        inverse = vtkMatrix4x4()
        vtkMatrix4x4.Invert(volume.GetMatrix(), inverse)
        eye = inverse.MultiplyPoint(list(camera.GetPosition()) + [1.0])
        point = peel.GetSurfacePoint()
        toward = sum(matrix.GetElement(r, 0) * (eye[r] / eye[3] - point[r]) for r in range(3))
        self.assertGreater(toward, 0.0, "the peel opens toward the eye in data space")
        world_x = [matrix.GetElement(r, 0) for r in range(3)]
        self.assertGreater(abs(world_x[0]), 1e-3, "turning the volume turns the peel")

        # Parallel projection: the view vector is minus the direction of
        # projection (in data space), not the direction to the eye.
        camera.ParallelProjectionOn()
        window.Render()
        dop = camera.GetDirectionOfProjection()
        view = inverse.MultiplyPoint([-dop[0], -dop[1], -dop[2], 0.0])
        toward = sum(matrix.GetElement(r, 0) * view[r] for r in range(3))
        self.assertGreater(toward, 0.0, "parallel projection: the peel opens toward the viewer")
        camera.ParallelProjectionOff()
        window.Render()  # the projection type is part of the ray caster's shader


        builds = mapper.GetNumberOfShaderBuilds()
        for angle in (20, 60, 140, 180):
            peel.SetAngle(angle)
            window.Render()
        self.assertEqual(mapper.GetNumberOfShaderBuilds(), builds)

        # Rendering never modified the input.
        scalars = vtk_to_numpy(phantom.GetDensityOutput().GetPointData().GetScalars())
        self.assertTrue((scalars == original).all(), "the input is not modified")


    def testSeveralPeels(self):
        """AddPeel, GetPeel(i), RemovePeel from Python, on the mapper and
        the filter: a second peel elsewhere opens the surface there too."""
        phantom = peelaway.vtkPeelPhantomSource()
        phantom.SetDimensions(48, 48, 48)
        phantom.Update()
        center, axes = [0.0] * 3, [0.0] * 3
        phantom.GetOuterEllipsoid(center, axes)
        peels = []
        for side in (-1.0, 1.0):
            peel = peelaway.vtkPeel()
            peel.SetSurfacePoint(center[0] + side * 0.5 * axes[0], center[1],
                                 center[2] + 0.85 * axes[2])
            peel.SetNormal(side * 0.5, 0, 0.85)
            peel.SetHalfExtents(7, 6, 7)
            peel.SetDepth(6)
            peel.SetAngle(110)
            peels.append(peel)
        mapper, volume, renderer, window = peel_pipeline(phantom, 128)
        camera = renderer.GetActiveCamera()
        camera.SetFocalPoint(center)
        camera.SetPosition(center[0], center[1] - 100, center[2] + 100)
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCamera()
        plain = grab(window)
        mapper.SetPeel(peels[0])
        one = grab(window)
        self.assertTrue(mapper.AddPeel(peels[1]))
        self.assertEqual(mapper.GetNumberOfPeels(), 2)
        self.assertIs(mapper.GetPeel(1), peels[1])
        self.assertIs(mapper.GetPeel(), peels[0])
        two = grab(window)
        opened_one = (abs(one - plain).max(axis=1) > 8).mean()
        opened_two = (abs(two - plain).max(axis=1) > 8).mean()
        self.assertGreater(opened_two, 1.5 * opened_one, "the second peel opens more surface")
        mapper.RemovePeel(peels[0])
        self.assertEqual(mapper.GetNumberOfPeels(), 1)
        self.assertIs(mapper.GetPeel(), peels[1])
        mapper.RemoveAllPeels()
        self.assertTrue((grab(window) == plain).all(), "no peels: the stock image")

        deform = peelaway.vtkPeelDeformFilter()
        deform.SetInputConnection(phantom.GetOutputPort(0))
        for peel in peels:
            deform.AddPeel(peel)
        self.assertEqual(deform.GetNumberOfPeels(), 2)
        deform.Update()
        self.assertEqual(deform.GetPeels().GetNumberOfPeels(), 2)

        # One stack for the mapper and the filter, from Python.
        mapper.SetPeels(deform.GetPeels())
        self.assertIs(mapper.GetPeels(), deform.GetPeels())
        self.assertEqual(mapper.GetNumberOfPeels(), 2)
        self.assertTrue((grab(window) == two).all(), "the shared stack draws both peels")
        changes = []
        deform.GetPeels().AddObserver(peelaway.vtkPeelStack.MembershipChangedEvent,
                                      lambda *args: changes.append(1))
        peels[1].SetAngle(100)
        self.assertEqual(changes, [], "moving a peel: no change of membership")
        deform.RemovePeel(peels[1])
        self.assertEqual((changes, mapper.GetNumberOfPeels()), ([1], 1))
        mapper.SetPeels(None)
        self.assertEqual(mapper.GetNumberOfPeels(), 0)
        self.assertIsNot(mapper.GetPeels(), deform.GetPeels())


if __name__ == "__main__":
    Testing.main([(TestPeelVolumeMapper, "test")])
