# Tests of the ParaView plugin: pvpython / pvbatch on scripts (plain add_test: ParaView's own test
# functions need its build tree). Debian's ParaView is built -O0 and starts slowly: small data,
# several checks per script.
find_program(HYBRIDVOLUME_PVPYTHON NAMES pvpython pvpython-pv5.11 DOC "ParaView's pvpython")
find_program(HYBRIDVOLUME_PVBATCH NAMES pvbatch pvbatch-pv5.11 DOC "ParaView's pvbatch")
set(hybridvolume_plugin_test_environment
  "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}"
  # The ray caster on all cores (ParaView's VTK defaults vtkSMPTools to Sequential).
  "VTK_SMP_BACKEND_IN_USE=STDThread")

if (HYBRIDVOLUME_PVPYTHON)
  add_test(NAME Plugin.ParaView
    COMMAND "${HYBRIDVOLUME_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestHybridVolumeParaView.py"
      --plugin "${HYBRIDVOLUME_PARAVIEW_PLUGIN_FILE}"
      --data "${HYBRIDVOLUME_DATA_DIR}"
      --baseline "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
  set_tests_properties(Plugin.ParaView PROPERTIES
    LABELS "HybridVolume;paraview"
    ENVIRONMENT "${hybridvolume_plugin_test_environment}"
    FAIL_REGULAR_EXPRESSION "FAIL|Traceback"
    PASS_REGULAR_EXPRESSION "0 failed checks"
    TIMEOUT 300)
endif ()

# MPI: neghip as "Hybrid Volume" under mpiexec -n 1, 2, 3 pvbatch (IceT, ordered compositing);
# the 2- and 3-rank images must equal the 1-rank image (50 dB, no pixel off by more than 4/255).
find_program(HYBRIDVOLUME_MPIEXEC NAMES mpiexec DOC "MPI launcher for the pvbatch test")
if (HYBRIDVOLUME_PVBATCH AND HYBRIDVOLUME_MPIEXEC)
  add_test(NAME Plugin.ParaViewParallel
    COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestHybridVolumeParallel.py"
      --pvbatch "${HYBRIDVOLUME_PVBATCH}" --mpiexec "${HYBRIDVOLUME_MPIEXEC}"
      --plugin "${HYBRIDVOLUME_PARAVIEW_PLUGIN_FILE}"
      --data "${HYBRIDVOLUME_DATA_DIR}"
      --work "${CMAKE_BINARY_DIR}/Testing/Temporary/plugin-parallel")
  set_tests_properties(Plugin.ParaViewParallel PROPERTIES
    LABELS "HybridVolume;paraview;mpi"
    ENVIRONMENT "${hybridvolume_plugin_test_environment}"
    FAIL_REGULAR_EXPRESSION "FAIL|Traceback"
    PASS_REGULAR_EXPRESSION "0 failed checks"
    PROCESSORS 2
    TIMEOUT 300)
endif ()

# The pvpython example (Examples/Python/paraview_hybrid_volume.py), the plugin found through
# PV_PLUGIN_PATH as a user would set it.
if (HYBRIDVOLUME_PVPYTHON)
  get_filename_component(hybridvolume_plugin_folder "${HYBRIDVOLUME_PARAVIEW_PLUGIN_FILE}"
    DIRECTORY)
  add_test(NAME Examples.ParaView.HybridVolume
    COMMAND "${HYBRIDVOLUME_PVPYTHON}" --force-offscreen-rendering
      "${PROJECT_SOURCE_DIR}/Examples/Python/paraview_hybrid_volume.py"
      "${HYBRIDVOLUME_DATA_DIR}/neghip.vti" --size 96 --compare-volume --volume-mode "Ray Cast Only"
      --output "${CMAKE_BINARY_DIR}/Testing/Temporary/example_paraview.png")
  set_tests_properties(Examples.ParaView.HybridVolume PROPERTIES
    LABELS "HybridVolume;paraview;examples"
    ENVIRONMENT "${hybridvolume_plugin_test_environment};PV_PLUGIN_PATH=${hybridvolume_plugin_folder}"
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* rays, .*Wrote .*example_paraview.png.*Volume \\(ParaView's own, Ray Cast Only\\): median"
    FAIL_REGULAR_EXPRESSION "Traceback|No 'Hybrid Volume'"
    TIMEOUT 300)
endif ()
