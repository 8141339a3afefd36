# The stability suite (label "stability"): hostile inputs and settings, each checked against the
# optical model's image (the reference) or an exact property; and a seeded random stress. Python
# scripts with the build tree's package, under the same Xvfb as the other tests.
foreach (group IN ITEMS nonfinite steps geometry face views scalars thin settings)
  add_test(NAME "Stability.${group}"
    COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestStability.py" -D "${HYBRIDVOLUME_DATA_DIR}" --group ${group})
  set_tests_properties("Stability.${group}" PROPERTIES
    LABELS "HybridVolume;stability"
    ENVIRONMENT "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}:${CMAKE_CURRENT_SOURCE_DIR}"
    FAIL_REGULAR_EXPRESSION "FAIL|Traceback"
    TIMEOUT 600)
endforeach ()
add_test(NAME Stability.RandomStress
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestRandomStress.py" --seed 1 --frames 400)
set_tests_properties(Stability.RandomStress PROPERTIES
  LABELS "HybridVolume;stability"
  ENVIRONMENT "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}:${CMAKE_CURRENT_SOURCE_DIR}"
  FAIL_REGULAR_EXPRESSION "FAIL|Traceback"
  TIMEOUT 600)
