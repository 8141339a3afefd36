vtk_module_add_module(HybridVolume::Filters
  CLASSES vtkHybridVolumeImageCompare)
