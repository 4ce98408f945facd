# The ParaView plugin in pvbatch (geosketch-pvbatch, under xvfb-run): the
# same rocks as the command line on every bundled map, and the documented
# paraview.simple example against its baseline.
set(GEOSKETCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that can import Debian's vtk")
add_test(NAME GeoSketch.ParaViewPlugin
  COMMAND ${GEOSKETCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewPlugin.py
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/geosketch-pvbatch"
    "$<TARGET_FILE:geosketch>"
    "${GEOSKETCH_DATA_DIR}/maps"
    "${CMAKE_SOURCE_DIR}/Documentation/examples/paraview_pipeline.py"
    "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/ParaViewFig14Cut.png")
set_tests_properties(GeoSketch.ParaViewPlugin PROPERTIES LABELS "paraview;render" TIMEOUT 900)
