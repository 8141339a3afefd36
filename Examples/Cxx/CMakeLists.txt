add_executable(HybridVolumeRender HybridVolumeRender.cxx)
target_link_libraries(HybridVolumeRender PRIVATE HybridVolume::Rendering
  VTK::IOImage VTK::IOXML VTK::ImagingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingCore VTK::RenderingVolume VTK::CommonCore)
vtk_module_autoinit(TARGETS HybridVolumeRender
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle HybridVolume::Rendering)
target_compile_definitions(HybridVolumeRender PRIVATE
  "HYBRIDVOLUME_DATA_DIR=\"${HYBRIDVOLUME_DATA_DIR}\"")
install(TARGETS HybridVolumeRender RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
