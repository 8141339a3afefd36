# A downstream project: finds the installed HybridVolume package and renders with the mapper.
cmake_minimum_required(VERSION 3.16)
project(HybridVolumeDownstream C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(HybridVolume REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore RenderingCore RenderingOpenGL2 RenderingVolume)
add_executable(downstream downstream.cxx)
target_link_libraries(downstream PRIVATE HybridVolume::Rendering VTK::CommonCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume)
vtk_module_autoinit(TARGETS downstream MODULES VTK::RenderingOpenGL2)
