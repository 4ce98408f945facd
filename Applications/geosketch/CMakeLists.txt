# The `geosketch` command line (../shared/spec/cli.md): one executable, one
# source file per sub-command.
add_executable(geosketch
  CommandLine.cxx
  InterpretCommand.cxx
  main.cxx)
target_link_libraries(geosketch PRIVATE GeoSketch::InterpretationKernel CLI11::CLI11)
install(TARGETS geosketch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
