# ctest driver: install the build tree into a prefix inside it and run the Python tests against
# the installed module with Debian's interpreter.
# Arguments: -DBUILD_DIR= -DWORK= -DPYTHON= -DPYTHON_DIR= -DTESTS= -DCLI=
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc}): ${err}")
endif()
file(GLOB module ${WORK}/prefix/${PYTHON_DIR}/steadymap*.so)
if(NOT module)
  message(FATAL_ERROR "install: no steadymap module in ${WORK}/prefix/${PYTHON_DIR}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/prefix/${PYTHON_DIR} STEADYMAP_CLI=${CLI}
                        ${PYTHON} ${TESTS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "python tests failed (${rc})")
endif()
