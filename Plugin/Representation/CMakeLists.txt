vtk_module_add_module(HybridVolume::ParaViewRepresentation
  # Built into the plugin's own library: nothing else to install or find at load time.
  FORCE_STATIC
  CLASSES vtkHybridVolumeRepresentation)

paraview_add_server_manager_xmls(
  XMLS HybridVolumeRepresentation.xml)
