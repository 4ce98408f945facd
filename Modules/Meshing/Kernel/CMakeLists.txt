# GeoSketch meshing kernel: marching tetrahedra, rock solids by CSG, the
# vertical cut along a polyline (more follows: volumes).
geosketch_add_kernel(Meshing
  SOURCES CreaseSplitting.cxx MarchingTetrahedra.cxx NarrowBandSampling.cxx ParallelFor.cxx PolylineCut.cxx RockSolids.cxx
  HEADERS CreaseSplitting.h MarchingTetrahedra.h NarrowBandSampling.h ParallelFor.h PolylineCut.h RockSolids.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel)
