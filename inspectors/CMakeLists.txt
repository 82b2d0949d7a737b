# inspectors: inspect, diff, render, evaluate, experiment reports. Reads archives through formats.
add_library(steadymap_inspectors
  src/evaluation.cc
  src/experiment.cc
  src/experiment_report.cc
  src/experiment_runner.cc
  src/inspect.cc)
target_include_directories(steadymap_inspectors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(steadymap_inspectors PUBLIC steadymap::formats PRIVATE nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
target_compile_definitions(steadymap_inspectors PRIVATE
  STEADYMAP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_experiment.py")
steadymap_target_options(steadymap_inspectors)
