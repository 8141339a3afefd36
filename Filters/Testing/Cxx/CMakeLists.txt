set(filters_tests TestHybridVolumeImageCompare)
create_test_sourcelist(filters_driver_sources hvFiltersTests.cxx TestHybridVolumeImageCompare.cxx)
add_executable(hvFiltersTests ${filters_driver_sources})
target_link_libraries(hvFiltersTests PRIVATE HybridVolume::Filters VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel)
foreach (test IN LISTS filters_tests)
  add_test(NAME "Filters.${test}" COMMAND hvFiltersTests "${test}")
  set_tests_properties("Filters.${test}" PROPERTIES LABELS "HybridVolume;filters")
endforeach ()
