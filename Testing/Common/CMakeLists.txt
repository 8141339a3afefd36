# hvTestScenes: the header-only test scenes (hvTestScenes.h) that every C++ test suite links,
# with the libraries its functions call.
add_library(hvTestScenes INTERFACE)
target_include_directories(hvTestScenes INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hvTestScenes INTERFACE
  HybridVolume::Rendering HybridVolume::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::RenderingCore VTK::RenderingVolume
  VTK::TestingCore)
