# GeoSketch implicit kernel: HBRBF interpolation, constraints from the map,
# fault surfaces and displacements, the geologic model (rock at a point).
geosketch_add_kernel(Implicit
  SOURCES FaultDisplacement.cxx FaultSurface.cxx GeologicModel.cxx Hbrbf.cxx MapConstraints.cxx
  HEADERS FaultDisplacement.h FaultSurface.h GeologicModel.h Hbrbf.h MapConstraints.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchInterpretationKernel)
