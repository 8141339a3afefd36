# Unit tests of the plain C++ core: no VTK, no OpenGL.
set(core_tests
  TestRayBoxClipping
  TestUnprojection
  TestTrilinearSampling
  TestCompositing
  TestFirstSampleAlignment
  TestBrickGrid
  TestReferenceClosedForm
  TestIsoSurface
  TestIntensityModes
  TestParallelFor
  TestKeptRegion
  TestPieces
  TestTail
  TestRefinement
  TestStepQuadrature
  TestRayCastKernels)
set(core_test_sources)
foreach (test IN LISTS core_tests)
  list(APPEND core_test_sources "${test}.cxx")
endforeach ()
create_test_sourcelist(core_driver_sources hvCoreTests.cxx ${core_test_sources})
add_executable(hvCoreTests ${core_driver_sources})
target_link_libraries(hvCoreTests PRIVATE HybridVolume::RenderingCore)
target_include_directories(hvCoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
foreach (test IN LISTS core_tests)
  add_test(NAME "Core.${test}" COMMAND hvCoreTests "${test}")
  set_tests_properties("Core.${test}" PROPERTIES LABELS "HybridVolume;core")
endforeach ()

# The ray-casting tests again with the baseline kernel forced (castRays runs x86-64-v3 where the
# CPU has it, as on the machines that run this suite; RayCastKernel).
foreach (test IN ITEMS TestBrickGrid TestIntensityModes TestKeptRegion TestPieces TestTail TestRefinement
    TestStepQuadrature TestRayCastKernels)
  add_test(NAME "Core.Baseline.${test}" COMMAND hvCoreTests "${test}")
  set_tests_properties("Core.Baseline.${test}" PROPERTIES LABELS "HybridVolume;core"
    ENVIRONMENT "HYBRIDVOLUME_RAY_CAST_KERNEL=baseline")
endforeach ()

# The sampling test again with the portable code that CPUs without SSE2 run (HV_VOLUME_SCALAR):
# its own executable, so that no translation unit mixes the two definitions of Field.
create_test_sourcelist(core_scalar_sources hvCoreScalarTests.cxx TestTrilinearSampling.cxx)
add_executable(hvCoreScalarTests ${core_scalar_sources})
target_link_libraries(hvCoreScalarTests PRIVATE HybridVolume::RenderingCore)
target_include_directories(hvCoreScalarTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(hvCoreScalarTests PRIVATE HV_VOLUME_SCALAR=1)
add_test(NAME Core.TestTrilinearSamplingScalar COMMAND hvCoreScalarTests TestTrilinearSampling)
set_tests_properties(Core.TestTrilinearSamplingScalar PROPERTIES LABELS "HybridVolume;core")
