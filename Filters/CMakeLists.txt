set(classes
  vtkPeel
  vtkPeelDeformFilter
  vtkPeelPhantomSource
  vtkPeelStack
  vtkPeelFeatureField
  vtkPeelTemplateSource)

vtk_module_add_module(PeelAway::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS vtkPeelCameraMath.h vtkPeelMath.h vtkPeelPickMath.h vtkPeelPlacementMath.h
    vtkPeelReachMath.h vtkPeelSamplingRules.h
  PRIVATE_HEADERS vtkPeelDeformWorker.h vtkPeelImageInterpolator.h vtkPeelMatrix.h)
# vtkPeelMath.h and vtkPeelSamplingRules.h are public, VTK-free headers built on GLM.
vtk_module_link(PeelAway::Filters PUBLIC glm::glm)
