# ctest driver: install the build tree into a prefix inside it and run the Python tests against
# the installed module with Debian's interpreter.
# Arguments: -DBUILD_DIR= -DWORK= -DPYTHON= -DPYTHON_DIR= -DPYTHON_DIR_GIVEN= -DTESTS= -DCLI=
# Without STEADYMAP_PYTHON_DIR given, the module must lie under lib/python3.X/dist-packages with X
# the minor version of PYTHON, and carry PYTHON's extension suffix (built for that interpreter).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${PYTHON} -c "import sys, sysconfig; print(f'{sys.version_info[0]}.{sys.version_info[1]}', sysconfig.get_config_var('EXT_SUFFIX'))"
                OUTPUT_VARIABLE interpreter OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PYTHON} does not run (${rc})")
endif()
separate_arguments(interpreter)
list(GET interpreter 0 version)
list(GET interpreter 1 suffix)
if(NOT PYTHON_DIR_GIVEN AND NOT PYTHON_DIR STREQUAL "lib/python${version}/dist-packages")
  message(FATAL_ERROR "install: the module's folder is ${PYTHON_DIR}, expected lib/python${version}/dist-packages (${PYTHON})")
endif()
file(GLOB module ${WORK}/prefix/${PYTHON_DIR}/steadymap*.so)
if(NOT module)
  message(FATAL_ERROR "install: no steadymap module in ${WORK}/prefix/${PYTHON_DIR}")
endif()
if(NOT module MATCHES "/steadymap${suffix}$")
  message(FATAL_ERROR "install: ${module} is not built for ${PYTHON} (extension suffix ${suffix})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/prefix/${PYTHON_DIR} STEADYMAP_CLI=${CLI}
                        ${PYTHON} ${TESTS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "python tests failed (${rc})")
endif()
