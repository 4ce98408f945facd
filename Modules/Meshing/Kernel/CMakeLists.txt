# GeoSketch meshing kernel: marching tetrahedra, rock solids by CSG, the
# vertical cut along a polyline, tetrahedral solids of the rocks (CGAL Mesh_3).
geosketch_add_kernel(Meshing
  SOURCES CsgTetrahedra.cxx MarchingTetrahedra.cxx NarrowBandSampling.cxx PolylineCut.cxx RockSolids.cxx
    RockVolumes.cxx SectionCaps.cxx
  HEADERS CsgTetrahedra.h MarchingTetrahedra.h NarrowBandSampling.h PolylineCut.h RockSolids.h RockVolumes.h SectionCaps.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel
  PRIVATE_LINK CGAL::CGAL)
