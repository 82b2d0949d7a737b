# The experiment matrix: data set index, plan (per source), runner (resume, failures), reports and the plot script's lookup.
steadymap_add_test(experiment_tests
  SOURCES config_test.cc dataset_index_test.cc emit_test.cc experiment_test.cc fingerprint_test.cc plot_test.cc source_plan_test.cc
          statistics_test.cc
  LIBS steadymap::experiment)
