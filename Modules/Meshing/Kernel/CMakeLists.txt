# GeoSketch meshing kernel: marching tetrahedra (more follows: rock solids by
# CSG, cuts, volumes).
geosketch_add_kernel(Meshing
  SOURCES MarchingTetrahedra.cxx
  HEADERS MarchingTetrahedra.h
  PUBLIC_LINK GeoSketchCoreKernel)
