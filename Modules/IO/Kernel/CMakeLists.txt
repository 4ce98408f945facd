# GeoSketch IO kernel: other modellers' tables (GemPy, LoopStructural /
# map2loop) to map documents.
geosketch_add_kernel(IO
  SOURCES CsvTable.cxx GempyImport.cxx ImportGeometry.cxx LoopImport.cxx
  HEADERS CsvTable.h GempyImport.h ImportGeometry.h LoopImport.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel)
