steadymap_add_test(partition_tests
  SOURCES label_table_test.cc partition_test.cc
  LIBS steadymap::partition)
