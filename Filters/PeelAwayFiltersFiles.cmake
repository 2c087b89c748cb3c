# The Filters module's files: Filters/CMakeLists.txt builds them for VTK, and
# the ParaView plugin's module (Module/ParaView/Plugin/PeelAwayFilters)
# builds the same files for ParaView's VTK.
set(peelaway_filters_classes
  vtkPeel
  vtkPeelDeformFilter
  vtkPeelPhantomSource
  vtkPeelStack
  vtkPeelFeatureField
  vtkPeelTemplateSource
  vtkPeelTransferFunction2D)
# Public, VTK-free headers built on GLM.
set(peelaway_filters_nowrap_headers
  vtkPeelCameraMath.h vtkPeelMath.h vtkPeelPickMath.h vtkPeelPlacementMath.h
  vtkPeelReachMath.h vtkPeelSamplingRules.h)
set(peelaway_filters_private_headers
  vtkPeelComponentRule.h vtkPeelDeformPipeline.h vtkPeelDeformWorker.h vtkPeelImageInterpolator.h
  vtkPeelMatrix.h)
