steadymap_add_test(simulator_tests
  SOURCES geometry_test.cc bend_test.cc traffic_test.cc determinism_test.cc
  LIBS steadymap::simulator)

# The written files read back through the converters' readers.
if(TARGET steadymap_converters)
  steadymap_add_test(simulator_files_tests
    SOURCES simulation_test.cc
    LIBS steadymap::simulator steadymap::converters nlohmann_json::nlohmann_json)
endif()

add_test(NAME simulate_cli
  COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/simulate_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_cli.cmake)

# The realism target of the along-track information on a sample of scans of every preset (the realism statistic).
if(TARGET steadymap_inspectors)
  steadymap_add_test(simulator_realism_tests
    SOURCES realism_target_test.cc ground_truth_target_test.cc
    LIBS steadymap::simulator steadymap_inspectors steadymap::converters)
endif()
