# python: the module `steadymap` (pybind11) over formats, ndt_om, localizer and the localize config
# loader. Built against Debian's /usr/bin/python3 (its numpy; the python3 first on PATH may be
# another interpreter), installed by `cmake --install` under <prefix>/lib/python3.X/dist-packages (STEADYMAP_PYTHON_DIR overrides).
# (Python_EXECUTABLE, Python and the pybind11 package are set and found by the top-level CMakeLists.txt.)
pybind11_add_module(steadymap_python MODULE src/module.cc)
set_target_properties(steadymap_python PROPERTIES OUTPUT_NAME steadymap LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(steadymap_python PRIVATE steadymap::formats steadymap::ndt_om steadymap::localizer steadymap::localize)
steadymap_target_options(steadymap_python)
set(STEADYMAP_PYTHON_DIR "" CACHE STRING
    "Where the Python module is installed, relative to the prefix (empty: lib/python3.X/dist-packages of the interpreter it is built for)")
if(STEADYMAP_PYTHON_DIR STREQUAL "" OR STEADYMAP_PYTHON_DIR MATCHES "^lib/python\\./")  # empty, or a tree configured with no version
  set(python_dir "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
  set(python_dir_given OFF)
else()
  set(python_dir ${STEADYMAP_PYTHON_DIR})
  set(python_dir_given ON)
endif()
install(TARGETS steadymap_python LIBRARY DESTINATION ${python_dir})

if(STEADYMAP_BUILD_TESTS AND TARGET steadymap)
  add_test(NAME python_installed_module
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed
                   -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${python_dir} -DPYTHON_DIR_GIVEN=${python_dir_given}
                   -DTESTS=${CMAKE_CURRENT_SOURCE_DIR}/tests/test_steadymap.py -DCLI=$<TARGET_FILE:steadymap>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_installed.cmake)
  set_tests_properties(python_installed_module PROPERTIES TIMEOUT 600)
endif()
