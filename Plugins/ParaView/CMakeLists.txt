# The ParaView plugin GeoSketchParaView: the same VTK modules as the main
# build (Modules/*/vtk.module), compiled again against ParaView's own VTK (9.2
# in Debian's ParaView 5.11, not ABI-compatible with Debian's VTK 9.1), and
# linked with the main build's kernel libraries, which use no VTK.
#
# Built by the main build (GEOSKETCH_PARAVIEW, an external project) or alone:
#   cmake -S Plugins/ParaView -B build/paraview -G Ninja -DGEOSKETCH_BUILD_DIR=$PWD/build
#   cmake --build build/paraview
cmake_minimum_required(VERSION 3.16)
project(GeoSketchParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

set(GEOSKETCH_BUILD_DIR "" CACHE PATH "The main GeoSketch build (its GeoSketchKernelTargets.cmake)")
if (NOT EXISTS "${GEOSKETCH_BUILD_DIR}/GeoSketchKernelTargets.cmake")
  message(FATAL_ERROR "GEOSKETCH_BUILD_DIR must be a configured GeoSketch build (no ${GEOSKETCH_BUILD_DIR}/GeoSketchKernelTargets.cmake)")
endif ()
get_filename_component(GEOSKETCH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

# Debian's ParaView config (paraview-dev) checks that the Python modules of
# python3-paraview exist, and python3-paraview conflicts with python3-vtk9
# (installing it removes Debian's VTK). The package is unpacked into a
# folder of its own instead (Scripts/setup.sh: apt-get download, dpkg-deb -x),
# and ParaView's config is read from a copy whose Python targets point there.
set(GEOSKETCH_PARAVIEW_PYTHON_ROOT "" CACHE PATH
  "Where python3-paraview is unpacked (its usr/lib/python3/dist-packages); empty: the system's")
set(paraview_config_dir "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11")
if (GEOSKETCH_PARAVIEW_PYTHON_ROOT AND EXISTS "${paraview_config_dir}/paraview-config.cmake")
  set(copy "${CMAKE_BINARY_DIR}/paraview-config")
  file(GLOB_RECURSE config_files RELATIVE "${paraview_config_dir}" "${paraview_config_dir}/*")
  foreach (f IN LISTS config_files)
    file(READ "${paraview_config_dir}/${f}" text)
    get_filename_component(dir "${paraview_config_dir}/${f}" DIRECTORY)
    # The libraries stay where they are; only the Python modules move.
    string(REPLACE "get_filename_component(_IMPORT_PREFIX \"\${CMAKE_CURRENT_LIST_FILE}\" PATH)"
      "set(_IMPORT_PREFIX \"${dir}\")" text "${text}")
    string(REPLACE "get_filename_component(PACKAGE_PREFIX_DIR \"\${CMAKE_CURRENT_LIST_DIR}/../../../../../../\" ABSOLUTE)"
      "set(PACKAGE_PREFIX_DIR \"/usr\")" text "${text}")
    string(REPLACE "set(_vtk_module_import_prefix \"\${CMAKE_CURRENT_LIST_DIR}\")"
      "set(_vtk_module_import_prefix \"${dir}\")" text "${text}")
    string(REPLACE "\${_vtk_module_import_prefix}/lib/x86_64-linux-gnu/vtk/hierarchy"
      "${GEOSKETCH_PARAVIEW_PYTHON_ROOT}/usr/lib/x86_64-linux-gnu/vtk/hierarchy" text "${text}")
    string(REPLACE "\${_IMPORT_PREFIX}/bin/pvpython"
      "${GEOSKETCH_PARAVIEW_PYTHON_ROOT}/usr/bin/pvpython" text "${text}")
    string(REPLACE "\${_IMPORT_PREFIX}/lib/python3/dist-packages"
      "${GEOSKETCH_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages" text "${text}")
    file(WRITE "${copy}/${f}.new" "${text}")
    file(RENAME "${copy}/${f}.new" "${copy}/${f}")
  endforeach ()
  set(ParaView_DIR "${copy}" CACHE PATH "ParaView's CMake config (a copy, see above)" FORCE)
endif ()
# (Only what a server-side plugin needs: the whole of ParaView asks for Qt
# modules Debian does not install with it.)
find_package(X11)
find_package(GLEW)
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
include("${GEOSKETCH_BUILD_DIR}/GeoSketchKernelTargets.cmake")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS plugins)
paraview_plugin_build(
  PLUGINS ${plugins}
  PLUGINS_FILE_NAME "geosketch.paraview.xml"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")
