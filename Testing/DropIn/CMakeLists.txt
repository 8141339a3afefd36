# Drop-in tests (issue 9): features of vtkVolumeMapper that VTK programs rely on, each rendered by
# this mapper and checked against the reference integrator and against VTK's own mapper. Python
# scripts with the build tree's package and the stability suite's scene helpers.
function (hybridvolume_dropin_test name)
  add_test(NAME "DropIn.${name}"
    COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py"
      -D "${HYBRIDVOLUME_DATA_DIR}" ${ARGN})
  set_tests_properties("DropIn.${name}" PROPERTIES
    LABELS "HybridVolume;dropin"
    ENVIRONMENT
      "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/../Stability"
    FAIL_REGULAR_EXPRESSION "FAIL|Traceback")
endfunction ()

hybridvolume_dropin_test(TestDropInShading)

# Complete VTK programs (Programs/), run unedited but for the mapper's import line, against their
# baselines (Baseline/), the reference and VTK's GPU mapper.
foreach (program IN ITEMS medical_ct_preset two_volumes crop_and_pick mip_angiography rgba_volume
    two_components)
  add_test(NAME "DropIn.Program.${program}"
    COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDropInPrograms.py"
      -D "${HYBRIDVOLUME_DATA_DIR}" --program ${program})
  set_tests_properties("DropIn.Program.${program}" PROPERTIES
    LABELS "HybridVolume;dropin"
    ENVIRONMENT "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}"
    FAIL_REGULAR_EXPRESSION "FAIL|Traceback")
endforeach ()
