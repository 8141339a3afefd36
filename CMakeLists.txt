cmake_minimum_required(VERSION 3.16)
# C as well as CXX: ParaView's CMake package try-compiles C (FindHDF5).
project(HybridVolume VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Binaries and libraries in one place each, so that tests and examples run from the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Installed binaries, libraries and the Python package find the project's libraries.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..")
include(CTest)

option(HYBRIDVOLUME_USE_PARAVIEW_VTK
  "Build against the VTK that ships inside ParaView (Debian's paraview-dev); OFF: any VTK >= 9.1"
  ON)
set(HYBRIDVOLUME_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder of the real volumes (.vti) used by the tests and the examples")

if (HYBRIDVOLUME_USE_PARAVIEW_VTK AND NOT VTK_DIR)
  find_path(HYBRIDVOLUME_PARAVIEW_VTK_DIR vtk-config.cmake
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk
          /usr/lib/cmake/paraview-5.11/vtk
    DOC "VTK package folder inside ParaView's CMake package")
  if (HYBRIDVOLUME_PARAVIEW_VTK_DIR)
    set(VTK_DIR "${HYBRIDVOLUME_PARAVIEW_VTK_DIR}" CACHE PATH "VTK package folder" FORCE)
  endif ()
endif ()

set(hybridvolume_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath
  RenderingCore RenderingVolume RenderingOpenGL2 opengl glew
  IOImage IOXML ImagingCore ImagingSources InteractionStyle
  WrappingPythonCore)
set(hybridvolume_vtk_test_components
  TestingCore TestingRendering FiltersSources FiltersCore RenderingVolumeOpenGL2)
find_package(VTK 9.1 REQUIRED
  COMPONENTS ${hybridvolume_vtk_components}
  OPTIONAL_COMPONENTS ${hybridvolume_vtk_test_components})
find_package(glm REQUIRED)
message(STATUS "HybridVolume: VTK ${VTK_VERSION} from ${VTK_DIR}")

option(HYBRIDVOLUME_KERNEL_BENCHMARK
  "Build the pass-2 kernels' microbenchmark (hvKernelBenchmark) where Google Benchmark is found"
  ON)

set(hybridvolume_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/HybridVolume")

add_subdirectory(Rendering/Core)
install(EXPORT HybridVolumeCore NAMESPACE HybridVolume::
  FILE HybridVolumeCore-targets.cmake DESTINATION "${hybridvolume_cmake_destination}")
export(EXPORT HybridVolumeCore NAMESPACE HybridVolume::
  FILE "${CMAKE_BINARY_DIR}/${hybridvolume_cmake_destination}/HybridVolumeCore-targets.cmake")

vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES HybridVolume::Rendering HybridVolume::Filters
  PROVIDES_MODULES hybridvolume_modules
  ENABLE_TESTS "${BUILD_TESTING}")

# The Python package's location, needed by the tests inside vtk_module_build.
vtk_module_python_default_destination(hybridvolume_python_destination)
set(HYBRIDVOLUME_PYTHON_BUILD_DIR
  "${CMAKE_BINARY_DIR}/${hybridvolume_python_destination}")
set(HYBRIDVOLUME_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
  "Python interpreter that imports VTK (tests and examples)")

# The shared test scenes, defined before vtk_module_build because the modules' own tests, which
# link them, are added inside it.
if (BUILD_TESTING)
  add_subdirectory(Testing/Common)
endif ()

set(BUILD_SHARED_LIBS ON)
vtk_module_build(
  MODULES ${hybridvolume_modules}
  INSTALL_EXPORT HybridVolume
  PACKAGE HybridVolume
  BUILD_WITH_KITS OFF
  ENABLE_WRAPPING ON
  USE_EXTERNAL OFF
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/HybridVolume"
  CMAKE_DESTINATION "${hybridvolume_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/HybridVolume"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/HybridVolume"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "1"
  TEST_DIRECTORY_NAME "Testing")

vtk_module_wrap_python(
  MODULES ${hybridvolume_modules}
  TARGET HybridVolume::Python
  INSTALL_EXPORT HybridVolumePython
  PYTHON_PACKAGE "hybridvolume"
  MODULE_DESTINATION "${hybridvolume_python_destination}"
  CMAKE_DESTINATION "${hybridvolume_cmake_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  SOABI "${Python3_SOABI}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
vtk_module_python_default_destination(_unused)
# The package's __init__.py imports every wrapped module so that
# `from hybridvolume import vtkHybridVolumeMapper` works.
configure_file(Wrapping/Python/__init__.py.in
  "${HYBRIDVOLUME_PYTHON_BUILD_DIR}/hybridvolume/__init__.py" COPYONLY)
install(FILES "${HYBRIDVOLUME_PYTHON_BUILD_DIR}/hybridvolume/__init__.py"
  DESTINATION "${hybridvolume_python_destination}/hybridvolume")

# The CMake package downstream projects find with find_package(HybridVolume).
include(CMakePackageConfigHelpers)
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${hybridvolume_cmake_destination}"
  FILE_NAME "HybridVolume-vtk-module-find-packages.cmake"
  MODULES ${hybridvolume_modules})
configure_package_config_file(CMake/HybridVolumeConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${hybridvolume_cmake_destination}/HybridVolumeConfig.cmake"
  INSTALL_DESTINATION "${hybridvolume_cmake_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${hybridvolume_cmake_destination}/HybridVolumeConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${hybridvolume_cmake_destination}/HybridVolumeConfig.cmake"
  "${CMAKE_BINARY_DIR}/${hybridvolume_cmake_destination}/HybridVolumeConfigVersion.cmake"
  DESTINATION "${hybridvolume_cmake_destination}")

# The ParaView plugin (Plugin/), where ParaView's CMake package is found (Debian's paraview-dev).
option(HYBRIDVOLUME_BUILD_PARAVIEW_PLUGIN
  "Build the ParaView plugin HybridVolume (representation \"Hybrid Volume\") where ParaView is found"
  ON)
set(HYBRIDVOLUME_HAS_PARAVIEW_PLUGIN OFF)
if (HYBRIDVOLUME_BUILD_PARAVIEW_PLUGIN)
  # Only what the plugin needs: asking for all of ParaView would ask for every VTK module (HDF5...).
  find_package(ParaView QUIET COMPONENTS RemotingViews)
  if (ParaView_FOUND AND COMMAND paraview_plugin_scan)
    set("_paraview_plugin_default_HybridVolume" ON)
    paraview_plugin_scan(
      PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
      PROVIDES_PLUGINS hybridvolume_plugins
      REQUIRES_MODULES hybridvolume_plugin_required_modules)
    set(hybridvolume_plugin_missing)
    foreach (module IN LISTS hybridvolume_plugin_required_modules)
      if (NOT TARGET "${module}")
        list(APPEND hybridvolume_plugin_missing "${module}")
      endif ()
    endforeach ()
    if (hybridvolume_plugin_missing)
      message(STATUS "HybridVolume: no ParaView plugin (missing ${hybridvolume_plugin_missing})")
    else ()
      # paraview_plugin_build builds the plugin's modules as a package named after the plugin,
      # HybridVolume, the name this project's own modules were built under above; vtkModule.cmake
      # refuses a second set under one name. The plugin's set installs nothing under that name
      # (its CMake files go to a folder of their own, its module is linked into the plugin), so
      # the flag is cleared for it and set again after.
      set_property(GLOBAL PROPERTY "_vtk_module_package_HybridVolume")
      paraview_plugin_build(
        RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
        LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
        CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/HybridVolumeParaViewPlugin"
        PLUGINS ${hybridvolume_plugins}
        TARGET HybridVolume::ParaViewPlugins)
      set_property(GLOBAL PROPERTY "_vtk_module_package_HybridVolume" "ON")
      set(HYBRIDVOLUME_HAS_PARAVIEW_PLUGIN ON)
      set(HYBRIDVOLUME_PARAVIEW_PLUGIN_FILE
        "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/HybridVolume/HybridVolume.so")
      message(STATUS "HybridVolume: ParaView ${ParaView_VERSION} plugin HybridVolume")
    endif ()
  else ()
    message(STATUS "HybridVolume: ParaView not found, no ParaView plugin")
  endif ()
endif ()

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
  if (HYBRIDVOLUME_HAS_PARAVIEW_PLUGIN)
    add_subdirectory(Plugin/Testing)
  endif ()
endif ()
