# Benchmarks (plain harness, not tests): bench_mapping compares the NDT-OM builder with OctoMap.
if(TARGET steadymap_pipeline)
  add_executable(bench_mapping bench_mapping.cc)
  target_link_libraries(bench_mapping PRIVATE steadymap::pipeline ${OCTOMAP_LIBRARIES} Threads::Threads)
  target_include_directories(bench_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_compile_definitions(bench_mapping PRIVATE STEADYMAP_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  steadymap_target_options(bench_mapping)
endif()

# ---- bench_localization (localizer engineer) --------------------------------------------------
# NDT-MCL update time and real-time factor for 250/500/1000 particles, and pcl::NDT on the same
# scans: the toy-world drive (steadymap_test_support, tests/support/toy_world.h) by default, or with
# --map a real traversal (bench_localization_real.cc: the localize job's sensor trajectory and
# deskew). PCL only in bench_localization_pcl.cc.
if(TARGET steadymap_pipeline AND TARGET steadymap_test_support)
  add_executable(bench_localization bench_localization.cc bench_localization_common.cc bench_localization_real.cc
                                    bench_localization_pcl.cc)
  target_link_libraries(bench_localization PRIVATE steadymap::pipeline steadymap_test_support ${PCL_COMMON_LIBRARIES}
                        ${PCL_FILTERS_LIBRARIES} ${PCL_REGISTRATION_LIBRARIES} ${PCL_KDTREE_LIBRARIES}
                        ${PCL_SEARCH_LIBRARIES} Threads::Threads)
  target_include_directories(bench_localization SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bench_localization PRIVATE ${PCL_DEFINITIONS})
  # GCC 12 reports Eigen's JacobiSVD inlined from pcl/registration/impl/ndt.hpp as maybe-uninitialized.
  set_source_files_properties(bench_localization_pcl.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  steadymap_target_options(bench_localization)
endif()
# ---- end bench_localization -------------------------------------------------------------------

# bench_auto_labels: the auto labeller's car recall and static precision on the real SemanticKITTI
# scans (docs/RESULTS.md, "Label-free partition").
if(TARGET steadymap_pipeline)
  add_executable(bench_auto_labels bench_auto_labels.cc)
  target_link_libraries(bench_auto_labels PRIVATE steadymap::pipeline)
  target_compile_definitions(bench_auto_labels PRIVATE STEADYMAP_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  steadymap_target_options(bench_auto_labels)
endif()
