# The plain C++ core, its unit tests and the fuzz driver of the ray caster, built with
# AddressSanitizer and UndefinedBehaviorSanitizer (any report fails: -fno-sanitize-recover). A
# project of its own, needing only GLM and a C++17 compiler, so that nothing of VTK is built with
# sanitizers; the main build runs it as the test Sanitizers.Core (RunSanitizers.cmake).
#   cmake -S Testing/Sanitizers -B build-sanitizers -G Ninja && cmake --build build-sanitizers
#   cd build-sanitizers && ctest --output-on-failure
cmake_minimum_required(VERSION 3.16)
# The version only names the core's library file here.
project(HybridVolumeSanitizers VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -O1: fast enough for the fuzz run to cover many cases, and stacks that still name every frame.
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Sanitize CACHE STRING "Build type" FORCE)
endif ()
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g" CACHE STRING "Flags of the Sanitize build type")
# GCC leaves float-cast-overflow out of -fsanitize=undefined: a NaN or an infinity cast to an
# integer (a table index, a bin) is exactly the undefined behaviour the fuzz cases provoke.
set(hybridvolume_sanitizer_flags
  -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
  -fno-sanitize-recover=all)
add_compile_options(${hybridvolume_sanitizer_flags})
# No forced inlining (hvInline.h): it only speeds the kernel's loop up, and with it the
# instrumented ray caster alone took 560 s of this test's 600 to compile (100 s without).
add_compile_definitions(HV_NO_FORCED_INLINE=1)
add_link_options(${hybridvolume_sanitizer_flags})

# What the core's CMake expects of the main project.
include(GNUInstallDirs)
enable_testing()
set(BUILD_TESTING ON)
find_package(glm REQUIRED)
find_package(Threads REQUIRED)

get_filename_component(hybridvolume_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# The ray caster's kernel for the baseline only: the x86-64-v3 kernel is the same source, and
# instrumented twice the ray caster alone took most of the test's time to compile.
set(HYBRIDVOLUME_X86_64_V3_KERNEL OFF CACHE BOOL "" FORCE)
# The core, its unit tests (Core.*) and the fuzz driver, exactly as the main build declares them.
add_subdirectory("${hybridvolume_root}/Rendering/Core" Core)
# (The core's tests bring the fuzz driver, Fuzz.RayCaster, with them: Rendering/Core/Testing.)

# Every test runs with the sanitizer options of this file unless the environment sets its own.
configure_file(SanitizerOptions.cmake.in SanitizerOptions.cmake @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_BINARY_DIR}/SanitizerOptions.cmake")
