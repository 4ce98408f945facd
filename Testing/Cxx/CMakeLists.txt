# VTK-style tests of the adapters: one driver, one function per test.
set(geosketch_cxx_tests
  TestClipRocksThroughGridNodes.cxx
  TestContactGraphFilter.cxx
  TestGeologicFieldImplicit.cxx
  TestHBRBFImplicit.cxx
  TestLayerCakeSource.cxx
  TestMapSymbolFilter.cxx
  TestMarchingTetrahedra.cxx
  TestPolylineCutFunction.cxx
  TestRockSolidsFilter.cxx
  TestSeriesCSG.cxx
  TestStrokePolyData.cxx
  TestStrokeSource.cxx)
# Image tests compare with Testing/Data/Baseline/<name>.png (or <name>_1.png).
# They open a render window: labelled `render` (the sanitizer build, with no
# display, runs `ctest -LE render`).
set(geosketch_image_tests
  TestMapPipeline.cxx
  TestBlockRender.cxx
  TestCutRender.cxx
  TestPolylineCutRender.cxx
  TestExplodedRender.cxx
  TestExplodedPinchOutRender.cxx
  TestContactGraphRender.cxx)
# The layer-cake pictures: one driver function, one test per section and view.
set(geosketch_section_renders
  fig06-fold:iso fig07-normal-fault:iso fig02-reverse-fault:iso fig04-blind-thrust:iso
  fig08-multiple-faults:front fig09-guided-texture:iso fig13-compression-texture:front
  fig14-illustrative:iso fig14-illustrative:front fig15-submerged:iso fig15-submerged:iso-heights)
# Tests that open a render window and check what is on it without a
# baseline: labelled `render` too.
set(geosketch_render_checks
  TestLegendFitsLongNames.cxx)
create_test_sourcelist(geosketch_cxx_sources GeoSketchCxxTests.cxx
  ${geosketch_cxx_tests} ${geosketch_image_tests} ${geosketch_render_checks} TestLayerCakeRender.cxx)
add_executable(GeoSketchCxxTests ${geosketch_cxx_sources})
target_link_libraries(GeoSketchCxxTests PRIVATE
  GeoSketch::Core GeoSketch::Interpretation GeoSketch::Implicit GeoSketch::ImplicitKernel GeoSketch::Meshing GeoSketch::MeshingKernel GeoSketch::LayerCake GeoSketch::Rendering VTK::ImagingHybrid VTK::FiltersCore
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
  VTK::TestingRendering)
vtk_module_autoinit(TARGETS GeoSketchCxxTests MODULES
  VTK::IOXML VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
foreach (test IN LISTS geosketch_cxx_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME GeoSketch.${name}
    COMMAND GeoSketchCxxTests ${name}
      -D "${GEOSKETCH_DATA_DIR}" -T "${CMAKE_CURRENT_BINARY_DIR}/Temporary"
      -S "${GEOSKETCH_SHARED_DIR}")
  set_tests_properties(GeoSketch.${name} PROPERTIES LABELS vtk)
endforeach ()
foreach (test IN LISTS geosketch_image_tests)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME GeoSketch.${name}
    COMMAND GeoSketchCxxTests ${name}
      -D "${GEOSKETCH_DATA_DIR}" -T "${CMAKE_CURRENT_BINARY_DIR}/Temporary"
      -V "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/${name}.png")
  set_tests_properties(GeoSketch.${name} PROPERTIES LABELS "vtk;image;render")
endforeach ()
foreach (test IN LISTS geosketch_render_checks)
  get_filename_component(name "${test}" NAME_WE)
  add_test(NAME GeoSketch.${name} COMMAND GeoSketchCxxTests ${name})
  set_tests_properties(GeoSketch.${name} PROPERTIES LABELS "vtk;render")
endforeach ()
foreach (render IN LISTS geosketch_section_renders)
  string(REPLACE ":" ";" parts "${render}")
  list(GET parts 0 section)
  list(GET parts 1 view)
  set(name "TestLayerCakeRender-${section}-${view}")
  add_test(NAME GeoSketch.${name}
    COMMAND GeoSketchCxxTests TestLayerCakeRender
      -D "${GEOSKETCH_DATA_DIR}" -T "${CMAKE_CURRENT_BINARY_DIR}/Temporary"
      -F "${section}.json" -W "${view}"
      -V "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/${name}.png")
  set_tests_properties(GeoSketch.${name} PROPERTIES LABELS "vtk;image;render")
endforeach ()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
