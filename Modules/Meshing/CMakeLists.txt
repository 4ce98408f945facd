set(classes
  vtkGeologicFieldImplicit
  vtkGeologicModelFilter
  vtkMarchingTetrahedra
  vtkPolylineCutFunction
  vtkPolylineCutRocks
  vtkRockSolidsFilter
  vtkSampledModel
  vtkSeriesCSG)
vtk_module_add_module(GeoSketch::Meshing
  CLASSES ${classes}
  SOURCES RockSolidBlocks.cxx
  NOWRAP_HEADERS PieceRequests.h RockSolidBlocks.h UpstreamFilter.h)
vtk_module_link(GeoSketch::Meshing PUBLIC GeoSketch::MeshingKernel)
