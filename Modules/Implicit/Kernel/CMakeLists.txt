# GeoSketch implicit kernel: HBRBF interpolation, constraints from the map,
# fault surfaces and displacements, the geologic model (rock at a point).
geosketch_add_kernel(Implicit
  SOURCES DisplacedSeries.cxx FaultDisplacement.cxx FaultSolution.cxx FaultSurface.cxx GeologicModel.cxx
    GeologicModeller.cxx GradientLengths.cxx Hbrbf.cxx LocalCorrection.cxx MapConstraints.cxx MapModeller.cxx ModelLegend.cxx SeriesSolution.cxx
  HEADERS DisplacedSeries.h FaultDisplacement.h FaultSolution.h FaultSurface.h GeologicModel.h GeologicModeller.h GradientLengths.h
    Hbrbf.h LocalCorrection.h MapConstraints.h MapModeller.h ModelLegend.h SeriesSolution.h
  PUBLIC_LINK GeoSketchCoreKernel GeoSketchInterpretationKernel)
# Eigen runs its dense products (the bulk of the LU of a large system) on
# OpenMP threads when it is compiled with OpenMP.
find_package(OpenMP COMPONENTS CXX)
if (OpenMP_CXX_FOUND)
  target_link_libraries(GeoSketchImplicitKernel PRIVATE OpenMP::OpenMP_CXX)
endif ()
# sqrt without errno lets the evaluation loops vectorise; `omp simd` (only
# the directive, no OpenMP run time) lets their sums use one accumulator per lane.
target_compile_options(GeoSketchImplicitKernel PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fopenmp-simd>)
