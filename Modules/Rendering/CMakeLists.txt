set(classes
  vtkClipRocksWithPlane
  vtkCutBlockScene
  vtkExplodeRocks
  vtkGeologicBlockScene
  vtkLayerCakeScene)
vtk_module_add_module(GeoSketch::Rendering
  CLASSES ${classes})
vtk_module_link(GeoSketch::Rendering PRIVATE GeoSketch::CoreKernel GeoSketch::MeshingKernel)
