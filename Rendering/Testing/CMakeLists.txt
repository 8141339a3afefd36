add_subdirectory(Cxx)

# Python: the wrapped classes from the build tree's package, with Debian's /usr/bin/python3.
add_test(NAME Rendering.Python.TestHybridVolumePython
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestHybridVolumePython.py"
    -D "${HYBRIDVOLUME_DATA_DIR}"
    -T "${CMAKE_BINARY_DIR}/Testing/Temporary"
    -V "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/TestHybridVolumePython.png")
set_tests_properties(Rendering.Python.TestHybridVolumePython PROPERTIES
  LABELS "HybridVolume;rendering;python"
  ENVIRONMENT "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}")

# The common mapper interface of VTK's ray casters (issue 9), called as VTK programs call it.
add_test(NAME Rendering.Python.TestHybridVolumeMapperInterface
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestHybridVolumeMapperInterface.py"
    -D "${HYBRIDVOLUME_DATA_DIR}")
set_tests_properties(Rendering.Python.TestHybridVolumeMapperInterface PROPERTIES
  LABELS "HybridVolume;rendering;python"
  ENVIRONMENT "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}"
  FAIL_REGULAR_EXPRESSION "FAIL|Traceback")
