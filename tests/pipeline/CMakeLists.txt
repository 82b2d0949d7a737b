# The jobs: the build's configuration and checkpoints, then end to end on simulated data, the
# real sample and the CLI (kill and resume, `steadymap localize`).
steadymap_add_test(pipeline_tests
  SOURCES mapper_config_test.cc labels_test.cc localize_config_test.cc checkpoint_test.cc localize_method_test.cc localizer_profiles_test.cc
    map_merge_job_test.cc localize_quality_test.cc
  LIBS steadymap::pipeline)

# Golden estimates of both localiser profiles on the toy world, any thread count (about 6 s).
steadymap_add_test(localizer_golden_tests
  SOURCES localizer_golden_test.cc
  LIBS steadymap::pipeline steadymap_test_support)

if(TARGET steadymap_simulator AND TARGET steadymap)
  steadymap_add_test(pipeline_build_tests
    SOURCES map_build_test.cc
    LIBS steadymap::pipeline steadymap::simulator)
  target_compile_definitions(pipeline_build_tests PRIVATE STEADYMAP_CLI="$<TARGET_FILE:steadymap>")
  add_dependencies(pipeline_build_tests steadymap)
endif()

# `steadymap localize` end to end on the tiny preset (about 45 s).
if(TARGET steadymap_simulator AND TARGET steadymap)
  # The kidnapping (a robustness experiment, not a CLI option) through its own small driver.
  add_executable(localize_kidnapped localize_kidnapped.cc)
  target_link_libraries(localize_kidnapped PRIVATE steadymap::pipeline)
  add_test(NAME pipeline_localize_cli
    COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DKIDNAPPED=$<TARGET_FILE:localize_kidnapped>
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/localize_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/localize_cli.cmake)
  set_tests_properties(pipeline_localize_cli PROPERTIES TIMEOUT 600)
endif()
