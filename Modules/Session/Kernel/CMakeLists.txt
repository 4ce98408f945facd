# GeoSketch session kernel: a map (or a section) sketched one stroke at a
# time, with undo and redo, its model (and a map's solids) kept up to date.
geosketch_add_kernel(Session
  SOURCES SectionSession.cxx SketchSession.cxx
  HEADERS SectionSession.h SketchSession.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchInterpretationKernel GeoSketchImplicitKernel GeoSketchMeshingKernel GeoSketchLayerCakeKernel)
