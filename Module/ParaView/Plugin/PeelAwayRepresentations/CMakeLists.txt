# vtkPeelVolumeRepresentation (ParaView's image volume representation drawn
# by vtkPeelVolumeMapper) and its proxy: the "Peel Volume" representation of
# image data; vtkPeelSurfacePickHelper runs its surface pick on the server
# for a click in the client.
vtk_module_add_module(PeelAway::Representations
  CLASSES vtkPeelSurfacePickHelper vtkPeelVolumeRepresentation)
paraview_add_server_manager_xmls(
  XMLS PeelAwayRepresentations.xml)
