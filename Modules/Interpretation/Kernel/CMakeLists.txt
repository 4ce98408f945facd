# GeoSketch interpretation kernel: contacts graph, rules, series, age order,
# symbol recognition.
geosketch_add_kernel(Interpretation
  SOURCES AgeOrder.cxx ContactGraph.cxx EdgeGrid.cxx MapInterpretation.cxx MapInterpreter.cxx RockNames.cxx SeriesLabels.cxx
    SeriesTree.cxx SymbolDrawings.cxx SymbolFeatures.cxx SymbolGroups.cxx SymbolRecognizer.cxx
  HEADERS AgeOrder.h ContactGraph.h MapInterpretation.h MapInterpreter.h RockNames.h SymbolDrawings.h SymbolFeatures.h
    SymbolGroups.h SymbolRecognizer.h
  PUBLIC_LINK GeoSketchCoreKernel
  PRIVATE_LINK CGAL::CGAL)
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
