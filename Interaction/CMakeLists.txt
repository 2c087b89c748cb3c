vtk_module_add_module(PeelAway::Interaction
  CLASSES
    vtkPeelRepresentation
    vtkPeelWidget
  SOURCES vtkPeelOutlineGeometry.cxx
  PRIVATE_HEADERS vtkPeelOutlineGeometry.h)
