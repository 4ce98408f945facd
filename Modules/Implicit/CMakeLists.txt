set(classes
  vtkHBRBFImplicit)
vtk_module_add_module(GeoSketch::Implicit
  CLASSES ${classes})
vtk_module_link(GeoSketch::Implicit PRIVATE GeoSketch::ImplicitKernel)
