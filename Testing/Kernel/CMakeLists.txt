if (GEOSKETCH_FUZZ)
  return()
endif ()
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(GeoSketchKernelTests
  TestAgeOrder.cxx
  TestAngleImage.cxx
  TestClipWithPlane.cxx
  TestContactGraph.cxx
  TestContactGraphCopy.cxx
  TestCsgBoxesAndBricks.cxx
  TestCsgPointNames.cxx
  TestCsgShortPaths.cxx
  TestCsgTetrahedra.cxx
  TestCsgTouchingSheets.cxx
  TestDigitNetwork.cxx
  TestDocuments.cxx
  TestDrawnMaps.cxx
  TestEdgeGrid.cxx
  TestFaultBlocksBetweenNodes.cxx
  TestFaultSurface.cxx
  TestFaultThrows.cxx
  TestGridPiece.cxx
  TestFuzzRegressions.cxx
  TestGeologicModel.cxx
  TestGeologicModeller.cxx
  TestHandwrittenAngle.cxx
  TestHbrbf.cxx
  TestImportTables.cxx
  TestKuhnTetrahedra.cxx
  TestLayerCakeMeshing.cxx
  TestLayerCakeModel.cxx
  TestLocalCorrection.cxx
  TestMonotoneField.cxx
  TestLargeBuffer.cxx
  TestMapConstraints.cxx
  TestMapInterpretation.cxx
  TestMapInterpreter.cxx
  TestMarchingTetrahedra.cxx
  TestNarrowBandSampling.cxx
  TestPeerModels.cxx
  TestPolylineCut.cxx
  TestPolylineFilters.cxx
  TestRockMesher.cxx
  TestRockSolids.cxx
  TestRockVolumes.cxx
  TestSectionCaps.cxx
  TestSegmentPredicates.cxx
  TestSectionSession.cxx
  TestSketchSession.cxx
  TestSeriesTree.cxx
  TestSurfaceOrientations.cxx
  TestSymbolGroups.cxx
  TestSymbolInterpretation.cxx
  TestSymbolRecognizer.cxx)
target_link_libraries(GeoSketchKernelTests PRIVATE
  GeoSketch::InterpretationKernel GeoSketch::ImplicitKernel GeoSketch::IOKernel GeoSketch::MeshingKernel GeoSketch::SessionKernel GeoSketch::LayerCakeKernel CGAL::CGAL GTest::gtest GTest::gtest_main
  GeoSketchDigitCorpus)
target_compile_definitions(GeoSketchKernelTests PRIVATE
  GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}"
  GEOSKETCH_SHARED_DIR="${GEOSKETCH_SHARED_DIR}"
  GEOSKETCH_TESTING_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(GeoSketchKernelTests DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS kernel)
# CGAL's arrangement and UBSan's vptr check (Modules/Interpretation/Kernel/
# CMakeLists.txt): the tests of the contacts graph's pieces (TestEdgeGrid)
# instantiate the arrangement's templates here too, and the dynamic linker
# binds the kernel library's calls of those inline functions to this
# executable's instrumented copies; so the check is off here as well.
if (GEOSKETCH_SANITIZE MATCHES "undefined|vptr")
  target_compile_options(GeoSketchKernelTests PRIVATE -fno-sanitize=vptr)
endif ()
