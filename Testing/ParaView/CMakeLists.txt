# The ParaView plugin in pvbatch (geosketch-pvbatch, under xvfb-run): the
# same rocks as the command line on every bundled map, the readers chosen
# for every map and section and the layer cakes of the sections, and the
# documented paraview.simple example against its baseline.
set(GEOSKETCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that can import Debian's vtk")
add_test(NAME GeoSketch.ParaViewPlugin
  COMMAND ${GEOSKETCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewPlugin.py
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/geosketch-pvbatch"
    "$<TARGET_FILE:geosketch>"
    "${GEOSKETCH_DATA_DIR}/maps"
    "${GEOSKETCH_DATA_DIR}/sections"
    "${CMAKE_SOURCE_DIR}/Documentation/examples/paraview_pipeline.py"
    "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/ParaViewFig14Cut.png"
    "${CMAKE_BINARY_DIR}/${GEOSKETCH_PYTHON_DESTINATION}")
set_tests_properties(GeoSketch.ParaViewPlugin PROPERTIES LABELS "paraview;render" TIMEOUT 900)

# Under MPI: 1, 2 and 4 ranks give the same rocks and volumes, and the
# example's picture on 2 ranks is the one-process baseline.
find_program(GEOSKETCH_MPIEXEC NAMES mpiexec mpirun REQUIRED)
add_test(NAME GeoSketch.ParaViewPluginMPI
  COMMAND ${GEOSKETCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewMPI.py
    "${GEOSKETCH_MPIEXEC}"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/geosketch-pvbatch"
    "${CMAKE_CURRENT_SOURCE_DIR}/RockVolumesMPI.py"
    "${CMAKE_SOURCE_DIR}/Documentation/examples/paraview_pipeline.py"
    "${GEOSKETCH_DATA_DIR}/maps/fig14-complex.json"
    "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/ParaViewFig14Cut.png"
    "${GEOSKETCH_DATA_DIR}/maps/fig14-complex.json" 50x50x18
    "${GEOSKETCH_DATA_DIR}/maps/fig10-normal-fault.json" 60x40x20)
set_tests_properties(GeoSketch.ParaViewPluginMPI PROPERTIES LABELS "paraview;mpi;render" TIMEOUT 900 RUN_SERIAL ON)
