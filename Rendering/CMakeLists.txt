set(shader_files
  glsl/vtkHybridVolumeBrickFacesFS.glsl
  glsl/vtkHybridVolumeBrickFacesVS.glsl
  glsl/vtkHybridVolumeDisplayFS.glsl
  glsl/vtkHybridVolumeKeptRegion.glsl
  glsl/vtkHybridVolumePreviewFS.glsl
  glsl/vtkHybridVolumeSliceHitsFS.glsl
  glsl/vtkHybridVolumeSlicesVS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT "${shader_file}"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  list(APPEND shader_headers "${shader_header}")
endforeach ()

vtk_module_add_module(HybridVolume::Rendering
  CLASSES vtkHybridVolumeMapper vtkHybridVolumePresets vtkHybridVolumeReference
  PRIVATE_CLASSES vtkHybridVolumeGL vtkHybridVolumeImageDisplay vtkHybridVolumePassOne
    vtkHybridVolumeScene vtkHybridVolumeSlicePass
  HEADERS vtkHybridVolumeSetMacros.h
  PRIVATE_HEADERS ${shader_headers}
  SOURCES ${shader_sources})
vtk_module_link(HybridVolume::Rendering PRIVATE HybridVolume::RenderingCore)
