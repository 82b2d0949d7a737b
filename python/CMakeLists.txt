# python: the module `steadymap` (pybind11) over formats, ndt_om, localizer and the localize config
# loader. Built against Debian's /usr/bin/python3 (its numpy; the python3 first on PATH may be
# another interpreter), installed by `cmake --install` under <prefix>/${STEADYMAP_PYTHON_DIR}.
# (Python3_EXECUTABLE and the pybind11 package are set and found by the top-level CMakeLists.txt.)
pybind11_add_module(steadymap_python MODULE src/module.cc)
set_target_properties(steadymap_python PROPERTIES OUTPUT_NAME steadymap LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(steadymap_python PRIVATE steadymap::formats steadymap::ndt_om steadymap::localizer steadymap::localize)
steadymap_target_options(steadymap_python)
set(STEADYMAP_PYTHON_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python module is installed, relative to the prefix")
install(TARGETS steadymap_python LIBRARY DESTINATION ${STEADYMAP_PYTHON_DIR})

if(STEADYMAP_BUILD_TESTS AND TARGET steadymap)
  add_test(NAME python_installed_module
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed
                   -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${STEADYMAP_PYTHON_DIR}
                   -DTESTS=${CMAKE_CURRENT_SOURCE_DIR}/tests/test_steadymap.py -DCLI=$<TARGET_FILE:steadymap>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_installed.cmake)
  set_tests_properties(python_installed_module PROPERTIES TIMEOUT 600)
endif()
