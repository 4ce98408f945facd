set(classes
  vtkMarchingTetrahedra
  vtkPolylineCutFunction
  vtkSeriesCSG)
vtk_module_add_module(GeoSketch::Meshing
  CLASSES ${classes})
vtk_module_link(GeoSketch::Meshing PRIVATE GeoSketch::MeshingKernel)
