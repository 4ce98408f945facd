# Installs the build into a fresh prefix and imports geosketch from there.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result OUTPUT_QUIET)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif ()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${PREFIX}/${PYTHON_DESTINATION}"
    ${PYTHON} "${SCRIPT}" "${SHARED}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if (NOT result EQUAL 0)
  message(FATAL_ERROR "import from the installed tree failed")
endif ()
string(FIND "${out}" "${PREFIX}" at)
if (at LESS 0)
  message(FATAL_ERROR "geosketch was not imported from ${PREFIX}")
endif ()
