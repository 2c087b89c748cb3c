"""peelaway from Python: build a template, read it with numpy, check values,
and pass it through Debian's vtk pipelines and back."""

import math

import numpy as np
from vtkmodules.test import Testing
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageExtractComponents

import peelaway


class TestPeelTemplateSource(Testing.vtkTest):
    def testValues(self):
        source = peelaway.vtkPeelTemplateSource()
        self.assertEqual(source.GetResolution(), (64, 64, 64))
        source.SetResolution(9, 5, 7)
        source.SetAngle(90.0)
        source.Update()
        image = source.GetOutput()
        self.assertEqual(image.GetDimensions(), (9, 5, 7))
        values = vtk_to_numpy(image.GetPointData().GetArray("PeelTemplate"))
        self.assertEqual(values.shape, (9 * 5 * 7, 4))
        # numpy order: x fastest; reshape to [k, j, i, component].
        grid = values.reshape(7, 5, 9, 4)
        x = np.linspace(-1, 1, 9)[None, None, :]
        z = np.linspace(-1, 1, 7)[:, None, None]
        # At 90 degrees the source of (x, y, z) is (z, y, -x).
        np.testing.assert_allclose(grid[..., 0], np.broadcast_to(z - x, (7, 5, 9)), atol=1e-6)
        np.testing.assert_allclose(grid[..., 1], 0.0, atol=0)
        np.testing.assert_allclose(grid[..., 2], np.broadcast_to(-x - z, (7, 5, 9)), atol=1e-6)
        # Point (x=0.5, z=0.5): vacated; (x=-0.5, z=0.5): flap over.
        self.assertEqual(grid[5, 2, 6, 3], 2.0)
        self.assertEqual(grid[5, 2, 2, 3], 3.0)
        source.ThesisRegionsOn()
        source.Update()
        thesis = vtk_to_numpy(source.GetOutput().GetPointData().GetScalars())
        self.assertFalse(np.any(thesis[:, 3] == 3.0))
        self.assertTrue(np.all(thesis[values[:, 3] == 3.0, 3] == 1.0))

    def testPipelines(self):
        # The output feeds a stock VTK filter, and the filter's output is an
        # ordinary vtkImageData.
        source = peelaway.vtkPeelTemplateSource()
        source.SetResolution(8, 8, 8)
        source.SetAngle(30.0)
        extract = vtkImageExtractComponents()
        extract.SetInputConnection(source.GetOutputPort())
        extract.SetComponents(3)
        extract.Update()
        regions = vtk_to_numpy(extract.GetOutput().GetPointData().GetScalars())
        self.assertEqual(set(np.unique(regions)), {0.0, 1.0, 2.0, 3.0})
        # And a vtkImageData made by VTK goes into PeelAway's setters' world.
        self.assertTrue(extract.GetOutput().IsA("vtkImageData"))

    def testClamping(self):
        source = peelaway.vtkPeelTemplateSource()
        source.SetAngle(270.0)
        self.assertEqual(source.GetAngle(), 180.0)
        source.SetResolution(1, 1000, 3)
        self.assertEqual(source.GetResolution(), (2, 512, 3))
        self.assertTrue(math.isclose(source.GetAngle(), 180.0))


if __name__ == "__main__":
    Testing.main([(TestPeelTemplateSource, "test")])
