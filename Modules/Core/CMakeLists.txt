set(classes
  vtkSectionStrokeSource
  vtkStrokeSource)
vtk_module_add_module(GeoSketch::Core
  CLASSES ${classes}
  SOURCES SectionStrokePolyData.cxx StrokePolyData.cxx
  HEADERS SMPParallelFor.h
  NOWRAP_HEADERS SectionStrokePolyData.h StrokePolyData.h)
vtk_module_link(GeoSketch::Core PUBLIC GeoSketch::CoreKernel)
