# The ParaView plugin "HybridVolume": the representation type "Hybrid Volume" of image data.
paraview_add_plugin(HybridVolume
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES HybridVolume::ParaViewRepresentation
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)
