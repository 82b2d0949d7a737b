steadymap_add_test(partition_tests
  SOURCES auto_labels_test.cc auto_labels_real_test.cc label_table_test.cc partition_test.cc partition_pinned_test.cc
  LIBS steadymap::partition)
