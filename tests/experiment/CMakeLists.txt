# The experiment matrix: plan, runner (resume, failures), reports and the plot script's lookup.
steadymap_add_test(experiment_tests
  SOURCES config_test.cc emit_test.cc experiment_test.cc plot_test.cc statistics_test.cc
  LIBS steadymap::experiment)
