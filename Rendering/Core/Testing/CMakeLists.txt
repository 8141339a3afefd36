add_subdirectory(Cxx)
# The fuzz driver in this build too: its cases check that skipping is lossless with the kernel
# this build runs (x86-64-v3 where the CPU has it; Testing/Sanitizers runs the baseline's).
add_subdirectory(Fuzz)

# The kernels' microbenchmark, where Google Benchmark is installed (not a test). The sanitizer
# build of the core leaves it out (HYBRIDVOLUME_KERNEL_BENCHMARK is the main build's option).
if (HYBRIDVOLUME_KERNEL_BENCHMARK)
  add_subdirectory(Benchmark)
endif ()
