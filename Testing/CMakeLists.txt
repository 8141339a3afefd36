# Tests across modules.
add_subdirectory(Accuracy)
add_subdirectory(Stability)
add_subdirectory(DropIn)

# The installed CMake package and Python package work for a downstream project.
add_test(NAME Package.Downstream
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Downstream"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Downstream"
    "-DPYTHON=${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "-DPYTHON_DESTINATION=${hybridvolume_python_destination}"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Downstream/RunDownstream.cmake")
set_tests_properties(Package.Downstream PROPERTIES LABELS "HybridVolume;package" TIMEOUT 600)

# The core and its unit tests under ASan and UBSan, and a 45-second fuzz run of the ray caster, in
# a build of their own (Sanitizers/). Both cores: it builds with two jobs.
add_test(NAME Sanitizers.Core
  COMMAND "${CMAKE_COMMAND}"
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Sanitizers"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Sanitizers"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-Dglm_DIR=${glm_DIR}"
    "-DCTEST=${CMAKE_CTEST_COMMAND}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Sanitizers/RunSanitizers.cmake")
set_tests_properties(Sanitizers.Core PROPERTIES LABELS "HybridVolume;sanitizers" TIMEOUT 600
  PROCESSORS 2)

# The Python example renders a real data set to a file.
add_test(NAME Examples.Python.RenderVolume
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Examples/Python/render_volume.py"
    "${HYBRIDVOLUME_DATA_DIR}/engine.vti" --size 96 --output
    "${CMAKE_BINARY_DIR}/Testing/Temporary/example_python.png")
set_tests_properties(Examples.Python.RenderVolume PROPERTIES LABELS "HybridVolume;examples"
  ENVIRONMENT "PYTHONPATH=${HYBRIDVOLUME_PYTHON_BUILD_DIR}"
  PASS_REGULAR_EXPRESSION "Wrote .*example_python.png")
# The C++ example (its camera turns between frames, so that every frame casts rays; with a
# fixed camera the frames after the first are labelled reused and the summary is the first's),
# and its fallback to the analytic volume where no data file exists.
add_test(NAME Examples.Cxx.RenderVolume
  COMMAND HybridVolumeRender "${HYBRIDVOLUME_DATA_DIR}/cthead8.vti" --size 96 --frames 3
    --output "${CMAKE_BINARY_DIR}/Testing/Temporary/example_cxx.png")
set_tests_properties(Examples.Cxx.RenderVolume PROPERTIES LABELS "HybridVolume;examples"
  PASS_REGULAR_EXPRESSION "2  ray cast.*last ray-cast frame \\(2\\): rays cast [1-9][0-9]*.*Wrote"
  FAIL_REGULAR_EXPRESSION "reused")
add_test(NAME Examples.Cxx.RenderVolumeFixedCamera
  COMMAND HybridVolumeRender "${HYBRIDVOLUME_DATA_DIR}/cthead8.vti" --size 96 --frames 2
    --turn 0 --output "${CMAKE_BINARY_DIR}/Testing/Temporary/example_cxx_fixed.png")
set_tests_properties(Examples.Cxx.RenderVolumeFixedCamera PROPERTIES
  LABELS "HybridVolume;examples"
  PASS_REGULAR_EXPRESSION "1  reused.*last ray-cast frame \\(0\\): rays cast [1-9][0-9]*.*Wrote")
# The benchmark (Testing/Benchmarks), a test of its code paths, never of its figures: a tiny run
# with every step (scene description, reference, interleaved rounds, thread scaling, the peer
# process, fresh-process memory, the ParaView and kernel rows, report, plots) where the "peer" interpreter is Debian's own
# Python, so that no pip wheel is needed; and --remake of the committed results.
add_test(NAME Benchmarks.Smoke
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/benchmark.py" --build-dir "${CMAKE_BINARY_DIR}"
    --datasets engine --transfer-functions steep --views oblique --sample-distances 2 1
    --size 48 --frames 1 --rounds 2
    --renderers hybrid-s1 hybrid-t1 hybrid-t2 pip-fixed-point pip-gpu pip-smart fixed-point
    --peer-python "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    --cache-dir "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark-cache"
    --output-dir "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark-smoke")
set_tests_properties(Benchmarks.Smoke PROPERTIES LABELS "HybridVolume;benchmark" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "ParaView row: 2 rank.*GPU Based.*Kernel row: BM_CastRays.*threads:2.*M samples/s.*Done in.*HEADLINE Ours / pip vtkFixedPointVolumeRayCastMapper \\(target"
  FAIL_REGULAR_EXPRESSION "PROBLEM")
# The features mode (blend modes, cropping, two components), a tiny run likewise.
add_test(NAME Benchmarks.SmokeFeatures
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/benchmark.py" --build-dir "${CMAKE_BINARY_DIR}"
    --features --datasets aneurism engine-2c --sample-distances 1 --size 32 --frames 1
    --rounds 1 --renderers hybrid-s1 pip-fixed-point --no-fresh-process-memory
    --peer-python "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    --cache-dir "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark-cache"
    --output-dir "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark-smoke-features")
set_tests_properties(Benchmarks.SmokeFeatures PROPERTIES LABELS "HybridVolume;benchmark"
  TIMEOUT 300
  PASS_REGULAR_EXPRESSION "aneurism/mip/oblique.*aneurism/crop/oblique.*engine-2c/smooth/oblique.*Done in"
  FAIL_REGULAR_EXPRESSION "PROBLEM")
add_test(NAME Benchmarks.Remake
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/benchmark.py"
    --remake "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/results/results.json"
    --output-dir "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark-remake")
set_tests_properties(Benchmarks.Remake PROPERTIES LABELS "HybridVolume;benchmark"
  PASS_REGULAR_EXPRESSION "Remade from .*HEADLINE")
# --compare of two runs (this mapper's change beside the peer's), on the committed results and a
# copy in which one case has changed.
add_test(NAME Benchmarks.Compare
  COMMAND "${HYBRIDVOLUME_PYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/test_compare.py"
    "${PROJECT_SOURCE_DIR}/Testing/Benchmarks/results/results.json"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark-compare")
set_tests_properties(Benchmarks.Compare PROPERTIES LABELS "HybridVolume;benchmark"
  PASS_REGULAR_EXPRESSION "is an error\n0 failed checks")
add_test(NAME Examples.Cxx.RenderVolumeAnalytic
  COMMAND HybridVolumeRender "${CMAKE_BINARY_DIR}/no-such-volume.vti" --size 64 --frames 1
    --output "${CMAKE_BINARY_DIR}/Testing/Temporary/example_analytic.png")
set_tests_properties(Examples.Cxx.RenderVolumeAnalytic PROPERTIES LABELS "HybridVolume;examples"
  PASS_REGULAR_EXPRESSION "No data file at .*analytic volume.*rays cast [1-9][0-9]*.*Wrote")
