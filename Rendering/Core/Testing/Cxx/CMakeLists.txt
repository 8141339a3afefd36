# Unit tests of the plain C++ core: no VTK, no OpenGL.
set(core_tests
  TestRayBoxClipping
  TestUnprojection
  TestTrilinearSampling
  TestCompositing
  TestFirstSampleAlignment
  TestBrickGrid
  TestReferenceClosedForm
  TestIsoSurface)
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
