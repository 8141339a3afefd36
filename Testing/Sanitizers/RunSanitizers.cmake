# Configures, builds and tests the sanitizer project (this folder) in WORK_DIR: the core's unit
# tests and a bounded fuzz run under ASan and UBSan. Fails when any step fails. The build folder
# is kept between runs, so that a second run only rebuilds what changed.
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCTEST=... [-DMAKE_PROGRAM=...]
#         [-DCXX_COMPILER=...] [-Dglm_DIR=...] [-DFUZZ_SECONDS=45] [-DJOBS=2]
#         -P RunSanitizers.cmake
if (NOT FUZZ_SECONDS)
  set(FUZZ_SECONDS 45)
endif ()
if (NOT JOBS)
  set(JOBS 2)
endif ()
function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif ()
endfunction ()

# A folder configured with another generator cannot be reconfigured: start it afresh.
if (EXISTS "${WORK_DIR}/CMakeCache.txt")
  file(STRINGS "${WORK_DIR}/CMakeCache.txt" cached REGEX "^CMAKE_GENERATOR:INTERNAL=")
  if (NOT cached STREQUAL "CMAKE_GENERATOR:INTERNAL=${GENERATOR}")
    file(REMOVE_RECURSE "${WORK_DIR}")
  endif ()
endif ()
set(configure_args -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}"
  "-DHYBRIDVOLUME_FUZZ_SECONDS=${FUZZ_SECONDS}")
foreach (setting IN ITEMS MAKE_PROGRAM CXX_COMPILER)
  if (${setting})
    list(APPEND configure_args "-DCMAKE_${setting}=${${setting}}")
  endif ()
endforeach ()
if (glm_DIR)
  list(APPEND configure_args "-Dglm_DIR=${glm_DIR}")
endif ()
run("${CMAKE_COMMAND}" ${configure_args})
run("${CMAKE_COMMAND}" --build "${WORK_DIR}" --parallel "${JOBS}")
execute_process(COMMAND "${CTEST}" --output-on-failure -j "${JOBS}"
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "sanitized core tests failed (${result}): see their output above; "
    "${WORK_DIR} has the build, hvFuzzRayCaster --help says how to rerun one fuzz case")
endif ()
