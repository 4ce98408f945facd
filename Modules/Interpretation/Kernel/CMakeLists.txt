# GeoSketch interpretation kernel: contacts graph, rules, series, age order.
add_library(GeoSketchInterpretationKernel
  AgeOrder.cxx
  ContactGraph.cxx
  MapInterpretation.cxx
  RockNames.cxx
  SymbolGroups.cxx)
add_library(GeoSketch::InterpretationKernel ALIAS GeoSketchInterpretationKernel)
target_include_directories(GeoSketchInterpretationKernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/geosketch>)
target_link_libraries(GeoSketchInterpretationKernel
  PUBLIC GeoSketchCoreKernel
  PRIVATE CGAL::CGAL)
install(TARGETS GeoSketchInterpretationKernel EXPORT GeoSketch
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES AgeOrder.h ContactGraph.h MapInterpretation.h RockNames.h SymbolGroups.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/geosketch)

# CGAL's arrangement static_casts its DCEL records (Arr_face, ...) to the
# derived Face/Halfedge/Vertex wrapper classes that the objects never are, by
# design (CGAL/Arrangement_2/Arrangement_2_iterators.h). UndefinedBehaviorSanitizer's
# vptr check reports that on the first use of any arrangement, so that one
# check is off here; every other UBSan check and AddressSanitizer stay on.
if (GEOSKETCH_SANITIZE MATCHES "undefined|vptr")
  target_compile_options(GeoSketchInterpretationKernel PRIVATE -fno-sanitize=vptr)
endif ()
