# GeoSketch core kernel: documents, JSON I/O, polyline geometry. No VTK.
add_library(GeoSketchCoreKernel
  DocumentError.cxx
  Geometry2.cxx
  JsonFields.cxx
  Lithology.cxx
  MapDocument.cxx
  MapDocumentIO.cxx
  PolylineFilters.cxx
  SectionDocument.cxx
  SegmentPredicates.cxx
  TextFile.cxx)
add_library(GeoSketch::CoreKernel ALIAS GeoSketchCoreKernel)
target_include_directories(GeoSketchCoreKernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/geosketch>)
target_link_libraries(GeoSketchCoreKernel
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL)
install(TARGETS GeoSketchCoreKernel EXPORT GeoSketch
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES
  DocumentError.h Geometry2.h JsonFields.h Lithology.h MapDocument.h MapDocumentIO.h
  PolylineFilters.h SectionDocument.h SegmentPredicates.h TextFile.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/geosketch)
