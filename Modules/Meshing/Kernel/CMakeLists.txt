# GeoSketch meshing kernel: marching tetrahedra, rock solids by CSG, the
# vertical cut along a polyline, tetrahedral solids of the rocks (CGAL Mesh_3).
geosketch_add_kernel(Meshing
  SOURCES CsgExtractor.cxx CsgGeneralPath.cxx CsgShortPaths.cxx CsgTetrahedra.cxx CsgTouchingSheets.cxx
    FaultBlocks.cxx FunctionClasses.cxx GridPiece.cxx MarchingTetrahedra.cxx ModelGrid.cxx ModelSampler.cxx NarrowBandSampling.cxx
    PolylineCut.cxx RockMesher.cxx RockSolids.cxx RockTerms.cxx RockVolumes.cxx SectionCaps.cxx SeriesSamples.cxx
  HEADERS CsgTetrahedra.h GridGeometry.h KuhnTetrahedra.h MarchingTetrahedra.h NarrowBandSampling.h PolylineCut.h RockSolids.h
    RockVolumes.h SectionCaps.h TriangleMesh.h FaultBlocks.h FunctionClasses.h GridPiece.h ModelGrid.h ModelSampler.h NodeSlots.h
    RockMesher.h RockTerms.h SeriesSamples.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchImplicitKernel
  PRIVATE_LINK CGAL::CGAL)
# (CsgExtractor.h, CsgPointNames.h and CsgTouchingSheets.h are the CSG
# extractor's own: not installed.)
