find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(GeoSketchCliTests TestBuildCommand.cxx TestImportCommand.cxx TestInterpretCommand.cxx TestQueryCommand.cxx
  TestRenderCommand.cxx TestReplayCommand.cxx TestSectionCommand.cxx TestViewCommand.cxx)
target_link_libraries(GeoSketchCliTests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML)
add_dependencies(GeoSketchCliTests geosketch)
target_compile_definitions(GeoSketchCliTests PRIVATE
  GEOSKETCH_EXECUTABLE="$<TARGET_FILE:geosketch>"
  GEOSKETCH_DATA_DIR="${GEOSKETCH_DATA_DIR}"
  GEOSKETCH_SHARED_DIR="${GEOSKETCH_SHARED_DIR}")
gtest_discover_tests(GeoSketchCliTests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)
