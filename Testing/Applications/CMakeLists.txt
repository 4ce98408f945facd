find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(GeoSketchCliTests TestBuildCommand.cxx TestImportCommand.cxx TestInterpretCommand.cxx TestQueryCommand.cxx
  TestReadAngleCommand.cxx TestRenderCommand.cxx TestReplayCommand.cxx TestSectionCommand.cxx TestViewCommand.cxx)
target_link_libraries(GeoSketchCliTests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML VTK::IOImage GeoSketchDigitCorpus)
add_dependencies(GeoSketchCliTests geosketch)
target_compile_definitions(GeoSketchCliTests PRIVATE
  GEOSKETCH_EXECUTABLE="$<TARGET_FILE:geosketch>"
  GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}"
  GEOSKETCH_SHARED_DIR="${GEOSKETCH_SHARED_DIR}"
  GEOSKETCH_TESTING_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(GeoSketchCliTests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)
# The files the commands write, in-process (no display).
add_executable(GeoSketchModelFilesTests TestRockSolidVtpFile.cxx)
target_link_libraries(GeoSketchModelFilesTests PRIVATE GTest::gtest GTest::gtest_main GeoSketchModelFiles
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(GeoSketchModelFilesTests PRIVATE GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}")
gtest_discover_tests(GeoSketchModelFilesTests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)
# The tests that open a window (a picture, the viewer) also carry the label
# `render`: the sanitizer build runs everything else, with no display
# (`ctest -LE render`). (Set after the discovery, by a script ctest reads
# after the discovered tests: gtest_discover_tests splits a list of labels.)
set(geosketch_cli_render_tests
  RenderCommand.PicturesOfAMapAndOfABuiltModel
  SectionCommand.DrawsAPicture
  ViewCommand.OpensAWindowAndWaits)
string(REPLACE ";" " " geosketch_cli_render_tests "${geosketch_cli_render_tests}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/RenderLabels.cmake"
  "set_tests_properties(${geosketch_cli_render_tests} PROPERTIES LABELS \"cli;render\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/RenderLabels.cmake")

# The pictures of `render` and `view` (which need an X display and fail
# without one): compared with Testing/Data/Baseline/ and checked by content.
add_executable(GeoSketchCliPictureTests TestRenderPictures.cxx TestViewPlayback.cxx)
target_link_libraries(GeoSketchCliPictureTests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  GeoSketch::CoreKernel GeoSketch::Rendering VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::TestingRendering)
vtk_module_autoinit(TARGETS GeoSketchCliPictureTests MODULES VTK::RenderingOpenGL2)
add_dependencies(GeoSketchCliPictureTests geosketch)
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
target_compile_definitions(GeoSketchCliPictureTests PRIVATE
  GEOSKETCH_EXECUTABLE="$<TARGET_FILE:geosketch>"
  GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}"
  GEOSKETCH_BASELINE_DIR="${CMAKE_SOURCE_DIR}/Testing/Data/Baseline"
  GEOSKETCH_VIEW_EVENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/ViewEvents"
  GEOSKETCH_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}/Temporary")
# Labelled `cli`, `image` and `render` by a script ctest reads after the
# discovered tests (gtest_discover_tests would split a list of labels).
gtest_discover_tests(GeoSketchCliPictureTests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/PictureLabels.cmake"
  "set_tests_properties(\${GeoSketchCliPictureTests_TESTS} PROPERTIES LABELS \"cli;image;render\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/PictureLabels.cmake")

# GeoSketch Studio (needs an X display: labelled `render`, as the pictures).
if (GEOSKETCH_STUDIO)
  add_executable(GeoSketchStudioTests TestStudio.cxx)
  target_link_libraries(GeoSketchStudioTests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
    GeoSketch::CoreKernel GeoSketch::LayerCakeKernel GeoSketch::Rendering VTK::CommonCore VTK::CommonDataModel VTK::IOImage
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::TestingRendering)
  vtk_module_autoinit(TARGETS GeoSketchStudioTests MODULES VTK::RenderingOpenGL2)
  add_dependencies(GeoSketchStudioTests geosketch geosketch-studio)
  target_compile_definitions(GeoSketchStudioTests PRIVATE
    GEOSKETCH_EXECUTABLE="$<TARGET_FILE:geosketch>"
    GEOSKETCH_STUDIO_EXECUTABLE="$<TARGET_FILE:geosketch-studio>"
    GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}"
    GEOSKETCH_BASELINE_DIR="${CMAKE_SOURCE_DIR}/Testing/Data/Baseline"
    GEOSKETCH_TEST_TEMP="${CMAKE_CURRENT_BINARY_DIR}/Temporary")
  gtest_discover_tests(GeoSketchStudioTests DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
    PROPERTIES ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/Temporary/xdg")

  # Scripted sessions with Qt Test (mouse and keys on the window).
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  add_executable(TestStudioSession TestStudioSession.cxx)
  set_target_properties(TestStudioSession PROPERTIES AUTOMOC ON)
  target_link_libraries(TestStudioSession PRIVATE GeoSketchStudio Qt5::Test nlohmann_json::nlohmann_json VTK::IOXML)
  vtk_module_autoinit(TARGETS TestStudioSession MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
    VTK::InteractionStyle VTK::GUISupportQt)
  target_compile_definitions(TestStudioSession PRIVATE GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}")
  add_test(NAME StudioSession COMMAND TestStudioSession)
  set_tests_properties(StudioSession PROPERTIES LABELS "studio;render" TIMEOUT 300
    ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/Temporary/xdg-session")
  # The section mode, sketched the same way.
  add_executable(TestStudioSection TestStudioSection.cxx)
  set_target_properties(TestStudioSection PROPERTIES AUTOMOC ON)
  target_link_libraries(TestStudioSection PRIVATE GeoSketchStudio Qt5::Test)
  vtk_module_autoinit(TARGETS TestStudioSection MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
    VTK::InteractionStyle VTK::GUISupportQt)
  add_test(NAME StudioSection COMMAND TestStudioSection)
  set_tests_properties(StudioSection PROPERTIES LABELS "studio;render" TIMEOUT 300
    ENVIRONMENT "XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/Temporary/xdg-section")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/StudioLabels.cmake"
    "set_tests_properties(\${GeoSketchStudioTests_TESTS} PROPERTIES LABELS \"studio;render\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/StudioLabels.cmake")
endif ()
