# The `geosketch` command line (../shared/spec/cli.md): one executable, one
# source file per sub-command.
add_executable(geosketch
  BuildCommand.cxx
  CommandLine.cxx
  ImportCommand.cxx
  InterpretCommand.cxx
  MapModel.cxx
  Progress.cxx
  QueryCommand.cxx
  main.cxx)
target_link_libraries(geosketch PRIVATE
  GeoSketch::InterpretationKernel GeoSketch::ImplicitKernel GeoSketch::IOKernel GeoSketch::Meshing VTK::CommonCore VTK::CommonExecutionModel VTK::IOXML CLI11::CLI11)
install(TARGETS geosketch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
