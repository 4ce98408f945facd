set(classes
  vtkContactGraphFilter
  vtkMapInterpretation
  vtkMapSymbolFilter)
vtk_module_add_module(GeoSketch::Interpretation
  CLASSES ${classes})
vtk_module_link(GeoSketch::Interpretation PUBLIC GeoSketch::InterpretationKernel)
