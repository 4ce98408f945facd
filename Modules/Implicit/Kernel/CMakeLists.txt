# GeoSketch implicit kernel: HBRBF interpolation (more of the implicit model
# follows: constraints from the map, faults, the geologic model).
add_library(GeoSketchImplicitKernel
  FaultSurface.cxx
  Hbrbf.cxx)
add_library(GeoSketch::ImplicitKernel ALIAS GeoSketchImplicitKernel)
target_include_directories(GeoSketchImplicitKernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/geosketch>)
target_link_libraries(GeoSketchImplicitKernel PUBLIC GeoSketchCoreKernel)
install(TARGETS GeoSketchImplicitKernel EXPORT GeoSketch
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES FaultSurface.h Hbrbf.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/geosketch)
