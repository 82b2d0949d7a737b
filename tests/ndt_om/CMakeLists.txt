steadymap_add_test(ndt_om_tests
  SOURCES map_builder_test.cc map_merge_test.cc ndt_om_builder_test.cc ray_traversal_test.cc
  LIBS steadymap::ndt_om)
