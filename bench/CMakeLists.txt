# Benchmarks (plain harness, not tests): bench_mapping compares the NDT-OM builder with OctoMap.
if(TARGET steadymap_mapper AND TARGET steadymap_converters)
  add_executable(bench_mapping bench_mapping.cc)
  target_link_libraries(bench_mapping PRIVATE steadymap::mapper steadymap::converters ${OCTOMAP_LIBRARIES} Threads::Threads)
  target_include_directories(bench_mapping PRIVATE ${PROJECT_SOURCE_DIR}/mapper/src)
  target_include_directories(bench_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_compile_definitions(bench_mapping PRIVATE STEADYMAP_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  steadymap_target_options(bench_mapping)
endif()
