# GeoSketch meshing kernel: marching tetrahedra and rock solids by CSG (more
# follows: cuts, volumes).
geosketch_add_kernel(Meshing
  SOURCES MarchingTetrahedra.cxx NarrowBandSampling.cxx RockSolids.cxx
  HEADERS MarchingTetrahedra.h NarrowBandSampling.h RockSolids.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel)
