# GeoSketch IO kernel: other modellers' tables (GemPy, LoopStructural /
# map2loop) to map documents, and rock surfaces to OBJ and GOCAD TSurf.
geosketch_add_kernel(IO
  SOURCES CsvTable.cxx GempyImport.cxx ImportGeometry.cxx LoopImport.cxx SurfaceFiles.cxx
  HEADERS CsvTable.h GempyImport.h ImportGeometry.h LoopImport.h SurfaceFiles.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel GeoSketchMeshingKernel)
