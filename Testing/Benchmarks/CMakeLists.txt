find_package(benchmark REQUIRED)
add_executable(BenchInterpret BenchInterpret.cxx)
target_link_libraries(BenchInterpret PRIVATE GeoSketch::InterpretationKernel benchmark::benchmark)
