# experiment: the paper's matrix (§V) as a plan of independent jobs, a runner that fork/execs the
# steadymap executable per job (crash isolation, resume), and the reports (results.csv, results.md,
# figures through scripts/plot_experiment.py). Runs are scored with the trajectory metrics of
# formats/core/trajectory_metrics.h.
steadymap_add_library(experiment
  SOURCES
    src/config.cc
    src/dataset_index.cc
    src/emit.cc
    src/findings.cc
    src/fingerprint.cc
    src/map_build_plan.cc
    src/plan.cc
    src/plan_checks.cc
    src/plan_modes.cc
    src/plot.cc
    src/process.cc
    src/profiles.cc
    src/report.cc
    src/runner.cc
    src/statistics.cc
  PUBLIC_LINK steadymap::formats
  PRIVATE_LINK steadymap::converters nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)

# The plot script is found at run time at <exe_dir>/../share/steadymap/plot_experiment.py (plot.h):
# in the build tree beside bin/ (copied at configure time, again whenever it changes), and installed.
configure_file(scripts/plot_experiment.py ${PROJECT_BINARY_DIR}/share/steadymap/plot_experiment.py COPYONLY)
install(PROGRAMS scripts/plot_experiment.py DESTINATION share/steadymap)
