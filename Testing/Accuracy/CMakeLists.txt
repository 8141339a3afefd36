create_test_sourcelist(accuracy_driver_sources hvAccuracyTests.cxx
  TestReferenceConvergence.cxx TestHybridVolumeAccuracy.cxx)
add_executable(hvAccuracyTests ${accuracy_driver_sources})
target_link_libraries(hvAccuracyTests PRIVATE hvTestScenes
  HybridVolume::Rendering HybridVolume::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume VTK::TestingCore)
vtk_module_autoinit(TARGETS hvAccuracyTests MODULES VTK::RenderingOpenGL2)
foreach (test IN ITEMS TestReferenceConvergence TestHybridVolumeAccuracy)
  add_test(NAME "Accuracy.${test}" COMMAND hvAccuracyTests "${test}" -D "${HYBRIDVOLUME_DATA_DIR}")
  set_tests_properties("Accuracy.${test}" PROPERTIES LABELS "HybridVolume;accuracy")
endforeach ()
