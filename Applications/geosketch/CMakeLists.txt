# The files `geosketch build` and `geosketch section` write (rock solids as
# .vtm, .ts or .obj, layer-cake models as .vtm, .gltf or .obj, pictures,
# each to a temporary name renamed): a library of their own, which GeoSketch
# Studio's export writes with too.
add_library(GeoSketchModelFiles STATIC OutputFiles.cxx RockSolidFiles.cxx RockSolidVtpFile.cxx SectionModelFiles.cxx)
target_include_directories(GeoSketchModelFiles PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(GeoSketchModelFiles PUBLIC
  GeoSketch::IOKernel GeoSketch::ImplicitKernel GeoSketch::Meshing GeoSketch::LayerCake VTK::CommonCore VTK::CommonDataModel VTK::IOCore VTK::IOXML
  VTK::IOImage VTK::RenderingCore)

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
  ReadAngleCommand.cxx
  RenderCommand.cxx
  ReplayCommand.cxx
  SectionCommand.cxx
  ViewCommand.cxx
  ViewWindow.cxx
  main.cxx)
target_link_libraries(geosketch PRIVATE GeoSketchModelFiles
  GeoSketch::InterpretationKernel GeoSketch::ImplicitKernel GeoSketch::IOKernel GeoSketch::SessionKernel GeoSketch::Core
  GeoSketch::Interpretation GeoSketch::Meshing GeoSketch::LayerCake GeoSketch::Rendering VTK::CommonCore VTK::CommonExecutionModel VTK::IOXML VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType CLI11::CLI11
  VTK::InteractionStyle VTK::InteractionWidgets)
vtk_module_autoinit(TARGETS geosketch MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::IOXML
  VTK::InteractionStyle)
install(TARGETS geosketch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
