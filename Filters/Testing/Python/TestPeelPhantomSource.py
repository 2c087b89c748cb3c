"""The phantom from Python: both outputs, numpy access, and the labels."""

import numpy as np
from vtkmodules.test import Testing
from vtkmodules.util.numpy_support import vtk_to_numpy

import peelaway


class TestPeelPhantomSource(Testing.vtkTest):
    def testOutputs(self):
        phantom = peelaway.vtkPeelPhantomSource()
        phantom.SetDimensions(32, 30, 28)
        phantom.Update()
        density = vtk_to_numpy(phantom.GetDensityOutput().GetPointData().GetScalars())
        labels = vtk_to_numpy(phantom.GetLabelOutput().GetPointData().GetScalars())
        self.assertEqual(density.shape, (32 * 30 * 28,))
        self.assertEqual(labels.dtype, np.uint8)
        self.assertEqual(set(np.unique(labels)), set(range(7)))
        feature = labels == peelaway.vtkPeelPhantomSource.Feature
        self.assertTrue(np.all(density[feature] > 120))
        self.assertTrue(np.all(density[labels == peelaway.vtkPeelPhantomSource.Background] <= 90))


if __name__ == "__main__":
    Testing.main([(TestPeelPhantomSource, "test")])
