# inspectors: inspect, diff, render, evaluate, experiment reports. Reads archives through formats.
add_library(steadymap_inspectors
  src/evaluation.cc
  src/inspect.cc)
target_include_directories(steadymap_inspectors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(steadymap_inspectors PUBLIC steadymap::formats PRIVATE nlohmann_json::nlohmann_json)
steadymap_target_options(steadymap_inspectors)
