# The core of the ray caster: plain C++17 with GLM, no VTK and no OpenGL (a plain CMake library,
# not a VTK module, so that nothing of VTK reaches it).
set(core_names hvCulling hvIntensity hvIsoSurface hvKeptRegion hvParallel hvRayCaster hvRayGeometry hvReference
  hvStepQuadrature hvTransferTable)
set(core_sources)
set(core_headers hvInline.h hvVolume.h)
foreach (name IN LISTS core_names)
  list(APPEND core_sources "${name}.cxx")
  list(APPEND core_headers "${name}.h")
endforeach ()

# hvRayCasterKernel.inl: the ray caster's kernel, included by hvRayCaster.cxx once per
# instruction set it is compiled for (not installed).
add_library(hvRenderingCore SHARED ${core_sources} ${core_headers} hvRayCasterKernel.inl)
add_library(HybridVolume::RenderingCore ALIAS hvRenderingCore)
set_target_properties(hvRenderingCore PROPERTIES
  EXPORT_NAME RenderingCore
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# The kernel for x86-64-v3 beside the baseline's (hvRayCaster.cxx; GCC on x86-64 only): off, the
# library has the baseline's alone (the sanitizer build: the same source, half the compile time).
option(HYBRIDVOLUME_X86_64_V3_KERNEL
  "Compile the ray caster's kernel for x86-64-v3 (AVX2, FMA) too, run where the CPU has it" ON)
if (NOT HYBRIDVOLUME_X86_64_V3_KERNEL)
  target_compile_definitions(hvRenderingCore PRIVATE HV_RAY_CAST_KERNEL_BASELINE_ONLY=1)
endif ()
include(GenerateExportHeader)
generate_export_header(hvRenderingCore
  EXPORT_MACRO_NAME HVRENDERINGCORE_EXPORT
  EXPORT_FILE_NAME "${CMAKE_CURRENT_BINARY_DIR}/hvRenderingCoreModule.h")
find_package(Threads REQUIRED)
target_link_libraries(hvRenderingCore PUBLIC glm::glm PRIVATE Threads::Threads)
target_include_directories(hvRenderingCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/HybridVolume>")
install(TARGETS hvRenderingCore EXPORT HybridVolumeCore
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES ${core_headers} "${CMAKE_CURRENT_BINARY_DIR}/hvRenderingCoreModule.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/HybridVolume")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
