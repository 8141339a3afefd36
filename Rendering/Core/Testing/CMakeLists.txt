add_subdirectory(Cxx)

# The kernels' microbenchmark, where Google Benchmark is installed (not a test). The sanitizer
# build of the core leaves it out (HYBRIDVOLUME_KERNEL_BENCHMARK is the main build's option).
if (HYBRIDVOLUME_KERNEL_BENCHMARK)
  add_subdirectory(Benchmark)
endif ()
