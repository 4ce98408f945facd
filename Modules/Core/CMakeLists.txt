set(classes
  vtkStrokeSource)
vtk_module_add_module(GeoSketch::Core
  CLASSES ${classes}
  HEADERS SMPParallelFor.h)
vtk_module_link(GeoSketch::Core PRIVATE GeoSketch::CoreKernel)
