# GeoSketch interpretation kernel: contacts graph, rules, series, age order,
# symbol recognition, handwritten angles.
# Tesseract (the handwritten angles) has no CMake config; GLOBAL so that the
# tests and tools link it too.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TESSERACT REQUIRED IMPORTED_TARGET GLOBAL tesseract lept)
geosketch_add_kernel(Interpretation
  SOURCES AgeOrder.cxx AngleImage.cxx ContactGraph.cxx DigitNetwork.cxx EdgeGrid.cxx HandwrittenAngle.cxx MapInterpretation.cxx MapInterpreter.cxx RockNames.cxx SeriesLabels.cxx
    SeriesTree.cxx SymbolDrawings.cxx SymbolFeatures.cxx SymbolGroups.cxx SymbolInterpretation.cxx SymbolRecognizer.cxx
  HEADERS AgeOrder.h AngleImage.h ContactGraph.h DigitNetwork.h HandwrittenAngle.h MapInterpretation.h MapInterpreter.h RockNames.h SymbolDrawings.h SymbolFeatures.h
    SymbolGroups.h SymbolInterpretation.h SymbolRecognizer.h
  PUBLIC_LINK GeoSketchCoreKernel
  PRIVATE_LINK CGAL::CGAL PkgConfig::TESSERACT)
# Where the digits model is found first (HandwrittenAngle.cxx): the source
# tree's Data/tessdata.
set_property(SOURCE HandwrittenAngle.cxx APPEND PROPERTY COMPILE_DEFINITIONS
  GEOSKETCH_TESSDATA_DIR="${CMAKE_SOURCE_DIR}/Data/tessdata")
# Installed where an installed program looks (<bin>/../share/geosketch/tessdata).
install(FILES "${CMAKE_SOURCE_DIR}/Data/tessdata/digits.traineddata" "${CMAKE_SOURCE_DIR}/Data/tessdata/digits.network"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/geosketch/tessdata")
# (ContactArrangement.h, EdgeGrid.h, SeriesLabels.h and SeriesTree.h are the
# contacts graph's own: not installed.)

# CGAL's arrangement static_casts its DCEL records (Arr_face, ...) to the
# derived Face/Halfedge/Vertex wrapper classes that the objects never are, by
# design (CGAL/Arrangement_2/Arrangement_2_iterators.h). UndefinedBehaviorSanitizer's
# vptr check reports that on the first use of any arrangement, so that one
# check is off here; every other UBSan check and AddressSanitizer stay on.
if (GEOSKETCH_SANITIZE MATCHES "undefined|vptr")
  target_compile_options(GeoSketchInterpretationKernel PRIVATE -fno-sanitize=vptr)
endif ()
