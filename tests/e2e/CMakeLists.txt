# End-to-end tests: the whole pipeline through the CLI (needs every module).
add_test(NAME e2e_experiment_tiny
  COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/experiment_tiny
          -DPYTHON=/usr/bin/python3 -P ${CMAKE_CURRENT_SOURCE_DIR}/experiment_tiny.cmake)
set_tests_properties(e2e_experiment_tiny PROPERTIES TIMEOUT 600 LABELS e2e)
