# vtkPeelVolumeRepresentation (ParaView's image volume representation drawn
# by vtkPeelVolumeMapper) and its proxy: the "Peel Volume" representation of
# image data.
vtk_module_add_module(PeelAway::Representations
  CLASSES vtkPeelVolumeRepresentation)
paraview_add_server_manager_xmls(
  XMLS PeelAwayRepresentations.xml)
