cmake_minimum_required(VERSION 3.16)
# VTK's config asks for MPI's C component, hence C as well as C++.
project(GeoSketch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(GEOSKETCH_KERNEL_ONLY
  "Build only the plain C++ kernel and its unit tests (no VTK), e.g. for sanitizer builds" OFF)
option(GEOSKETCH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(GEOSKETCH_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GEOSKETCH_STUDIO "Build GeoSketch Studio, the sketching application (Qt 5)" ON)
# Off in the sanitizer build: Debian's python3 is not instrumented, and a
# sanitized extension module loads into it only with the sanitizer runtime
# preloaded (LD_PRELOAD), which then reports on Python itself.
option(GEOSKETCH_WRAP_PYTHON "Wrap the VTK adapters for Python (package geosketch) and test the wrapping" ON)
set(GEOSKETCH_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. address,undefined")

include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed programs and Python modules find the project's libraries beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..;$ORIGIN")

if (GEOSKETCH_SANITIZE)
  add_compile_options(-fsanitize=${GEOSKETCH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GEOSKETCH_SANITIZE})
endif ()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CGAL REQUIRED)

enable_testing()
set(GEOSKETCH_DATA_DIR "${CMAKE_SOURCE_DIR}/Data")
set(GEOSKETCH_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
  "The shared folder with the specifications and worked examples")

# The kernel: plain C++ on Eigen and CGAL, no VTK.
include(CMake/GeoSketchKernel.cmake)
add_subdirectory(Modules/Core/Kernel)
add_subdirectory(Modules/Interpretation/Kernel)
add_subdirectory(Modules/Implicit/Kernel)
add_subdirectory(Modules/Meshing/Kernel)
add_subdirectory(Modules/IO/Kernel)
add_subdirectory(Modules/LayerCake/Kernel)
add_subdirectory(Modules/Session/Kernel)
# The kernel's targets for other builds on this tree: the ParaView plugin
# (Plugins/ParaView) compiles the VTK modules again against ParaView's own VTK
# and links these libraries, which do not depend on VTK.
get_property(geosketch_kernel_targets GLOBAL PROPERTY GEOSKETCH_KERNEL_TARGETS)
export(TARGETS ${geosketch_kernel_targets} NAMESPACE GeoSketch::
  FILE "${CMAKE_BINARY_DIR}/GeoSketchKernelTargets.cmake")

if (NOT GEOSKETCH_KERNEL_ONLY AND NOT GEOSKETCH_FUZZ)
  set(geosketch_vtk_components
    CommonCore CommonDataModel CommonExecutionModel IOXML FiltersCore FiltersGeneral FiltersGeometry ImagingHybrid
    InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation CommonTransforms IOImage TestingRendering)
  if (GEOSKETCH_WRAP_PYTHON)
    list(APPEND geosketch_vtk_components WrappingPythonCore Python)
  endif ()
  if (GEOSKETCH_STUDIO)
    # (Asked for here, at the top: VTK's Qt modules found in a subdirectory
    # miss their targets elsewhere.)
    list(APPEND geosketch_vtk_components GUISupportQt)
    find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
  endif ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${geosketch_vtk_components})
  find_package(CLI11 REQUIRED)

  # The VTK adapters: one VTK module per kernel module.
  vtk_module_find_modules(geosketch_module_files "${CMAKE_SOURCE_DIR}/Modules")
  vtk_module_scan(
    MODULE_FILES ${geosketch_module_files}
    REQUEST_MODULES GeoSketch::Core GeoSketch::Interpretation GeoSketch::Implicit GeoSketch::Meshing GeoSketch::LayerCake GeoSketch::Rendering
    PROVIDES_MODULES geosketch_modules
    ENABLE_TESTS OFF)
  vtk_module_build(
    MODULES ${geosketch_modules}
    INSTALL_EXPORT GeoSketch
    ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/geosketch"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/geosketch"
    VERSION "${PROJECT_VERSION}")

  # Python: `import geosketch` from the build tree (PYTHONPATH) and once installed.
  if (GEOSKETCH_WRAP_PYTHON)
    set(GEOSKETCH_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
    vtk_module_wrap_python(
      MODULES ${geosketch_modules}
      TARGET GeoSketch::Python
      PYTHON_PACKAGE geosketch
      MODULE_DESTINATION "${GEOSKETCH_PYTHON_DESTINATION}"
      CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/geosketch"
      LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      INSTALL_HEADERS OFF
      BUILD_STATIC OFF)
    configure_file(Wrapping/Python/geosketch/__init__.py
      "${CMAKE_BINARY_DIR}/${GEOSKETCH_PYTHON_DESTINATION}/geosketch/__init__.py" COPYONLY)
    install(FILES Wrapping/Python/geosketch/__init__.py
      DESTINATION "${GEOSKETCH_PYTHON_DESTINATION}/geosketch")
  endif ()

  add_subdirectory(Applications)

  # The ParaView plugin (Plugins/ParaView): the same VTK modules built again
  # against ParaView's own VTK, as a project of its own on this build's
  # kernel libraries, with bin/geosketch-pvbatch and bin/geosketch-pvpython.
  option(GEOSKETCH_PARAVIEW
    "Build the ParaView plugin GeoSketchParaView (Debian's paraview-dev, python3-paraview unpacked)" OFF)
  set(GEOSKETCH_PARAVIEW_PYTHON_ROOT "" CACHE PATH
    "Where python3-paraview is unpacked (dpkg-deb -x): it conflicts with python3-vtk9")
  if (GEOSKETCH_PARAVIEW)
    if (NOT EXISTS "${GEOSKETCH_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages/paraview")
      message(FATAL_ERROR "GEOSKETCH_PARAVIEW needs GEOSKETCH_PARAVIEW_PYTHON_ROOT: the folder python3-paraview is "
        "unpacked into (apt-get download python3-paraview; dpkg-deb -x python3-paraview_*.deb FOLDER)")
    endif ()
    include(ExternalProject)
    set(geosketch_paraview_build "${CMAKE_BINARY_DIR}/paraview")
    ExternalProject_Add(GeoSketchParaViewPlugin
      SOURCE_DIR "${CMAKE_SOURCE_DIR}/Plugins/ParaView"
      BINARY_DIR "${geosketch_paraview_build}"
      CMAKE_ARGS
        "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
        "-DGEOSKETCH_BUILD_DIR=${CMAKE_BINARY_DIR}"
        "-DGEOSKETCH_PARAVIEW_PYTHON_ROOT=${GEOSKETCH_PARAVIEW_PYTHON_ROOT}"
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      DEPENDS ${geosketch_kernel_targets})
    set(GEOSKETCH_PARAVIEW_PLUGIN_DIR "${geosketch_paraview_build}/lib/paraview-5.11/plugins")
    set(GEOSKETCH_PARAVIEW_PLUGIN "${GEOSKETCH_PARAVIEW_PLUGIN_DIR}/GeoSketchParaView/GeoSketchParaView.so")
    foreach (program pvbatch pvpython)
      set(PROGRAM ${program})
      set(WRAPPER geosketch-${program})
      set(PYTHON_ROOT "${GEOSKETCH_PARAVIEW_PYTHON_ROOT}")
      set(PLUGIN_DIR "${GEOSKETCH_PARAVIEW_PLUGIN_DIR}")
      set(PLUGIN_LIBRARY "${GEOSKETCH_PARAVIEW_PLUGIN}")
      set(HELPERS "${CMAKE_SOURCE_DIR}/Plugins/ParaView/Python") # (geosketch_paraview.py: ShowRocks)
      # (pvpython comes with python3-paraview, pvbatch with paraview.)
      if (program STREQUAL "pvpython")
        set(EXECUTABLE "${GEOSKETCH_PARAVIEW_PYTHON_ROOT}/usr/bin/pvpython")
      else ()
        set(EXECUTABLE "/usr/bin/pvbatch")
      endif ()
      configure_file(Plugins/ParaView/Scripts/geosketch-pvbatch.in "${CMAKE_BINARY_DIR}/geosketch-${program}.sh" @ONLY)
      file(COPY "${CMAKE_BINARY_DIR}/geosketch-${program}.sh" DESTINATION "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}"
        FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
      file(RENAME "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/geosketch-${program}.sh"
        "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/geosketch-${program}")
    endforeach ()
  endif ()
endif ()

add_subdirectory(Testing)
