# Rendering tests of vtkHybridVolumeMapper: regression images (baselines in ../Data/Baseline),
# the lossless property, settings and bad input. They open offscreen windows: run ctest under
# Xvfb (see the README).
set(rendering_tests
  TestHybridVolumeBadInput
  TestHybridVolumeBlendModes
  TestHybridVolumeCellData
  TestHybridVolumeComponents
  TestHybridVolumeCropping
  TestHybridVolumeCulling
  TestHybridVolumeInteraction
  TestHybridVolumePassOneSampling
  TestHybridVolumeTransforms
  TestHybridVolumeLossless
  TestHybridVolumeOldContext
  TestHybridVolumeOpaqueActor
  TestHybridVolumeRealData
  TestHybridVolumeScalarTypes
  TestHybridVolumeSettings
  TestHybridVolumeVectorMode
  TestHybridVolumeViewports)
set(rendering_test_sources)
foreach (test IN LISTS rendering_tests)
  list(APPEND rendering_test_sources "${test}.cxx")
endforeach ()
create_test_sourcelist(rendering_driver_sources hvRenderingTests.cxx ${rendering_test_sources})
add_executable(hvRenderingTests ${rendering_driver_sources})
target_link_libraries(hvRenderingTests PRIVATE
  hvTestScenes
  HybridVolume::Rendering
  HybridVolume::RenderingCore
  HybridVolume::Filters
  VTK::InteractionStyle
  VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersSources VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::TestingCore
  VTK::TestingRendering
  # VTK's own mappers, for the side-by-side comparisons (blend modes, cropping).
  VTK::ImagingCore VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS hvRenderingTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingVolumeOpenGL2)

set(baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
set(temporary_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temporary_dir}")

# hybridvolume_rendering_test(<ctest name> <test function> [args...]): baseline <ctest name>.png
function (hybridvolume_rendering_test name function)
  add_test(NAME "Rendering.${name}"
    COMMAND hvRenderingTests "${function}"
      -D "${HYBRIDVOLUME_DATA_DIR}"
      -T "${temporary_dir}"
      -V "${baseline_dir}/${name}.png"
      ${ARGN})
  set_tests_properties("Rendering.${name}" PROPERTIES LABELS "HybridVolume;rendering")
endfunction ()

foreach (case IN ITEMS
    "aneurism steep perspective" "aneurism smooth parallel"
    "engine steep parallel" "engine smooth perspective"
    "cthead8 steep perspective" "cthead8 smooth parallel"
    "aneurism iso perspective" "engine iso parallel")
  string(REPLACE " " ";" fields "${case}")
  list(GET fields 0 data)
  list(GET fields 1 tf)
  list(GET fields 2 projection)
  hybridvolume_rendering_test("TestHybridVolume_${data}_${tf}_${projection}"
    TestHybridVolumeRealData --data ${data} --tf ${tf} --projection ${projection})
endforeach ()
# The intensity blend modes against their reference and VTK's mappers, lossless skipping.
foreach (mode IN ITEMS max min average additive)
  hybridvolume_rendering_test("TestHybridVolumeBlend_${mode}" TestHybridVolumeBlendModes
    --mode ${mode})
endforeach ()
hybridvolume_rendering_test(TestHybridVolumeOpaqueActor TestHybridVolumeOpaqueActor)
hybridvolume_rendering_test(TestHybridVolumeViewports TestHybridVolumeViewports)
hybridvolume_rendering_test(TestHybridVolumeLossless TestHybridVolumeLossless)
hybridvolume_rendering_test(TestHybridVolumeSettings TestHybridVolumeSettings)
hybridvolume_rendering_test(TestHybridVolumeBadInput TestHybridVolumeBadInput)
hybridvolume_rendering_test(TestHybridVolumeCulling TestHybridVolumeCulling)
foreach (case IN ITEMS cropping clipping slices)
  hybridvolume_rendering_test("TestHybridVolumeCropping_${case}" TestHybridVolumeCropping
    --case ${case})
endforeach ()
if (TARGET VTK::RenderingVolumeOpenGL2)
  hybridvolume_rendering_test(TestHybridVolumeCropping_vtk TestHybridVolumeCropping --case vtk)
endif ()
hybridvolume_rendering_test(TestHybridVolumeScalarTypes TestHybridVolumeScalarTypes)
hybridvolume_rendering_test(TestHybridVolumeCellData TestHybridVolumeCellData)
hybridvolume_rendering_test(TestHybridVolumeComponents TestHybridVolumeComponents)
hybridvolume_rendering_test(TestHybridVolumeVectorMode TestHybridVolumeVectorMode)
hybridvolume_rendering_test(TestHybridVolumePassOneSampling TestHybridVolumePassOneSampling)
foreach (case IN ITEMS composite iso preview slices inside)
  hybridvolume_rendering_test("TestHybridVolumeTransforms_${case}" TestHybridVolumeTransforms
    --case ${case})
endforeach ()
hybridvolume_rendering_test(TestHybridVolumeInteraction_preview TestHybridVolumeInteraction
  --frame preview)
hybridvolume_rendering_test(TestHybridVolumeInteraction_still TestHybridVolumeInteraction
  --frame still)
hybridvolume_rendering_test(TestHybridVolumeOldContext TestHybridVolumeOldContext)
set_tests_properties(Rendering.TestHybridVolumeOldContext PROPERTIES
  ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.1"
  SKIP_RETURN_CODE 125)
