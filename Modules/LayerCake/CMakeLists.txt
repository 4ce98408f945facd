set(classes
  vtkLayerCakeSource
  vtkLithologyPatternSource)
vtk_module_add_module(GeoSketch::LayerCake
  CLASSES ${classes})
vtk_module_link(GeoSketch::LayerCake PRIVATE GeoSketch::LayerCakeKernel)
