# Installs the build tree into a fresh prefix, then builds and runs the downstream project
# against that install, and imports the Python package from it.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DPYTHON=... -DPYTHON_DESTINATION=...
#         -DGENERATOR=... -P RunDownstream.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/install")
function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif ()
endfunction ()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DHybridVolume_DIR=${prefix}/lib/cmake/HybridVolume")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/downstream")
set(ENV{PYTHONPATH} "${prefix}/${PYTHON_DESTINATION}")
run("${PYTHON}" "${SOURCE_DIR}/check_installed_python.py" "${prefix}")
