add_test(NAME inspect_cli
  COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DWRITER_SAMPLE=$<TARGET_FILE:write_sample_archive>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/inspect_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/inspect_cli.cmake)
steadymap_add_test(inspectors_tests
  SOURCES evaluation_test.cc experiment_test.cc
  LIBS steadymap_inspectors)
