# GeoSketch implicit kernel: HBRBF interpolation (more of the implicit model
# follows: constraints from the map, faults, the geologic model).
geosketch_add_kernel(Implicit
  SOURCES FaultSurface.cxx Hbrbf.cxx
  HEADERS FaultSurface.h Hbrbf.h
  PUBLIC_LINK GeoSketchCoreKernel)
