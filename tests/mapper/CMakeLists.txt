steadymap_add_test(mapper_tests
  SOURCES label_table_test.cc mapper_config_test.cc ndt_om_builder_test.cc partition_test.cc ray_traversal_test.cc checkpoint_test.cc
  LIBS steadymap::mapper)

# End-to-end tests: simulated data, the real sample, and the CLI (kill and resume).
if(TARGET steadymap_simulator AND TARGET steadymap_converters AND TARGET steadymap)
  steadymap_add_test(mapper_build_tests
    SOURCES map_build_test.cc
    LIBS steadymap::mapper steadymap::simulator steadymap::converters)
  target_include_directories(mapper_build_tests PRIVATE ${PROJECT_SOURCE_DIR}/mapper/src)
  target_compile_definitions(mapper_build_tests PRIVATE STEADYMAP_CLI="$<TARGET_FILE:steadymap>")
  add_dependencies(mapper_build_tests steadymap)
endif()
