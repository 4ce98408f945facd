set(classes
  vtkStrokeSource)
vtk_module_add_module(GeoSketch::Core
  CLASSES ${classes}
  SOURCES StrokePolyData.cxx
  HEADERS SMPParallelFor.h
  NOWRAP_HEADERS StrokePolyData.h)
vtk_module_link(GeoSketch::Core PUBLIC GeoSketch::CoreKernel)
