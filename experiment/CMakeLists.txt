# experiment: the paper's matrix (§V) as a plan of independent jobs, a runner that fork/execs the
# steadymap executable per job (crash isolation, resume), and the reports (results.csv, results.md,
# figures through scripts/plot_experiment.py). Evaluation of a run comes from inspectors.
if(NOT TARGET steadymap_inspectors)
  message(FATAL_ERROR "the experiment module needs the inspectors module (add it to STEADYMAP_MODULES)")
endif()
add_library(steadymap_experiment
  src/plan.cc
  src/report.cc
  src/runner.cc)
add_library(steadymap::experiment ALIAS steadymap_experiment)
target_include_directories(steadymap_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(steadymap_experiment
  PUBLIC steadymap::formats
  PRIVATE steadymap_inspectors nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
target_compile_definitions(steadymap_experiment PRIVATE
  STEADYMAP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_experiment.py")
steadymap_target_options(steadymap_experiment)
