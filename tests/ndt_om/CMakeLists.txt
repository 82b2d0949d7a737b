steadymap_add_test(ndt_om_tests
  SOURCES ndt_om_builder_test.cc ray_traversal_test.cc
  LIBS steadymap::ndt_om)
