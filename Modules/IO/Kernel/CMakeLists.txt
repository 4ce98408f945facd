# GeoSketch IO kernel: other modellers' tables (GemPy, LoopStructural /
# map2loop) to map documents, rock surfaces to OBJ and GOCAD TSurf, textured
# layer blocks to OBJ/MTL and glTF.
geosketch_add_kernel(IO
  SOURCES CsvTable.cxx FaultExtent.cxx FaultThrows.cxx GempyImport.cxx ImportGeometry.cxx LoopImport.cxx SurfaceFiles.cxx SurfaceOrientations.cxx TexturedMeshFiles.cxx
  HEADERS CsvTable.h FaultExtent.h FaultThrows.h GempyImport.h ImportGeometry.h LoopImport.h SurfaceFiles.h SurfaceOrientations.h TexturedMeshFiles.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel GeoSketchMeshingKernel)
