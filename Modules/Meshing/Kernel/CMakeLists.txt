# GeoSketch meshing kernel: marching tetrahedra and rock solids by CSG (more
# follows: cuts, volumes).
geosketch_add_kernel(Meshing
  SOURCES MarchingTetrahedra.cxx NarrowBandSampling.cxx ParallelFor.cxx RockSolids.cxx
  HEADERS MarchingTetrahedra.h NarrowBandSampling.h ParallelFor.h RockSolids.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel)
