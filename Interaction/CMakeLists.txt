vtk_module_add_module(PeelAway::Interaction
  CLASSES
    vtkPeelRepresentation
    vtkPeelWidget)
