# The microbenchmark of the pass-2 kernels (hvKernelBenchmark): built only where Google Benchmark
# is installed (Debian: libbenchmark-dev). Not a test: run it by hand, e.g.
#   build/bin/hvKernelBenchmark --dataset engine
# It reads the real data set with VTK's XML reader where VTK is part of the build (the main
# build); without VTK only the kernels on the synthetic volume run.
find_package(benchmark QUIET)
if (NOT benchmark_FOUND)
  message(STATUS "HybridVolume: Google Benchmark not found, hvKernelBenchmark is not built")
  return ()
endif ()
add_executable(hvKernelBenchmark hvKernelBenchmark.cxx)
target_link_libraries(hvKernelBenchmark PRIVATE HybridVolume::RenderingCore benchmark::benchmark)
if (TARGET VTK::IOXML AND TARGET VTK::CommonDataModel)
  target_link_libraries(hvKernelBenchmark PRIVATE VTK::IOXML VTK::CommonDataModel)
  target_compile_definitions(hvKernelBenchmark PRIVATE
    HV_BENCHMARK_WITH_VTK "HV_BENCHMARK_DATA_DIR=\"${HYBRIDVOLUME_DATA_DIR}\"")
endif ()
