# GeoSketch layer-cake kernel (the section workflow): the operations on the
# boundaries, the section's CGAL constrained Delaunay triangulation, the
# conformal texture map, the extruded layer blocks and the rock patterns.
geosketch_add_kernel(LayerCake
  SOURCES ConformalMap.cxx ConstrainedTriangulation.cxx LayerCakeModel.cxx LayerSolids.cxx LayerTexturing.cxx
    LithologyPatterns.cxx ProjectedDrawings.cxx SectionCurves.cxx SectionMesh.cxx
  HEADERS ConformalMap.h ConstrainedTriangulation.h LayerCakeModel.h LayerSolids.h LayerTexturing.h
    LithologyPatterns.h ProjectedDrawings.h SectionCurves.h SectionMesh.h
  PUBLIC_LINK GeoSketchCoreKernel
  PRIVATE_LINK CGAL::CGAL)
