# GeoSketch session kernel: a map sketched one stroke at a time, with undo
# and redo, its model and solids kept up to date.
geosketch_add_kernel(Session
  SOURCES SketchSession.cxx
  HEADERS SketchSession.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchInterpretationKernel GeoSketchImplicitKernel GeoSketchMeshingKernel)
