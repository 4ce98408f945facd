# `import geosketch` with Debian's /usr/bin/python3, from the build tree and
# after `cmake --install` into a fresh prefix.
set(GEOSKETCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that can import Debian's vtk")
add_test(NAME GeoSketch.PythonImportBuildTree
  COMMAND ${CMAKE_COMMAND} -E env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${GEOSKETCH_PYTHON_DESTINATION}"
    ${GEOSKETCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestPipeline.py "${GEOSKETCH_SHARED_DIR}")
add_test(NAME GeoSketch.PythonImportInstalled
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
    -DPYTHON=${GEOSKETCH_PYTHON}
    -DPYTHON_DESTINATION=${GEOSKETCH_PYTHON_DESTINATION}
    -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/TestPipeline.py
    -DSHARED=${GEOSKETCH_SHARED_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/TestInstalled.cmake)
set_tests_properties(GeoSketch.PythonImportBuildTree GeoSketch.PythonImportInstalled
  PROPERTIES LABELS python)

# The documented Python example: the map pipeline by ports, a stroke
# appended, the picture made again (rendering: under xvfb-run).
add_test(NAME GeoSketch.PythonMapPipelineExample
  COMMAND ${CMAKE_COMMAND} -E env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${GEOSKETCH_PYTHON_DESTINATION}"
    ${GEOSKETCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/TestMapPipelineExample.py
    "${CMAKE_SOURCE_DIR}/Documentation/examples/map_pipeline.py" "${GEOSKETCH_DATA_DIR}"
    "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/MapPipelineExample.png")
set_tests_properties(GeoSketch.PythonMapPipelineExample PROPERTIES LABELS "python;render")
