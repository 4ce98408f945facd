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
