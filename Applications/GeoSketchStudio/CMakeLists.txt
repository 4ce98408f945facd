# GeoSketch Studio (cli.md `geosketch-studio`): the sketching application,
# Qt 5 with QVTKOpenGLNativeWidget, on the sketch session and the VTK
# adapters. The window and its parts are a library of their own, which the
# scripted sessions (Testing/Applications, Qt Test) drive as a user does.
set(CMAKE_AUTOMOC ON)
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
add_library(GeoSketchStudio STATIC
  Autosave.cxx
  CanvasView.cxx
  LayerTable.cxx
  MapCanvas.cxx
  ModelGltf.cxx
  Pictures.cxx
  SectionCanvas.cxx
  SectionReplay.cxx
  SectionWindow.cxx
  SectionWorker.cxx
  SeriesTree.cxx
  SessionWorker.cxx
  SketchFiles.cxx
  SketchMenus.cxx
  SketchWindow.cxx
  StrokeReplay.cxx
  StudioWindow.cxx)
target_include_directories(GeoSketchStudio PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# (Q_SIGNALS, Q_SLOTS, Q_EMIT: the keyword `emit` clashes with a function of TBB's headers.)
target_compile_definitions(GeoSketchStudio PUBLIC QT_NO_KEYWORDS)
target_link_libraries(GeoSketchStudio PUBLIC
  GeoSketchModelFiles GeoSketch::SessionKernel GeoSketch::InterpretationKernel GeoSketch::ImplicitKernel GeoSketch::IOKernel
  GeoSketch::LayerCakeKernel GeoSketch::Core GeoSketch::Meshing GeoSketch::LayerCake GeoSketch::Rendering
  VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingCore
  Qt5::Widgets nlohmann_json::nlohmann_json)

add_executable(geosketch-studio main.cxx)
target_link_libraries(geosketch-studio PRIVATE GeoSketchStudio nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS geosketch-studio MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
  VTK::GUISupportQt)
install(TARGETS geosketch-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
