# simulator: synthetic multi-day traversals in the exact Oxford Radar RobotCar layout, with
# network-like labels and kept-apart truth (the embedded default data set).
steadymap_add_library(simulator
  SOURCES
    src/bend.cc
    src/day.cc
    src/ground.cc
    src/labels.cc
    src/lidar.cc
    src/nav.cc
    src/path.cc
    src/presets.cc
    src/primitives.cc
    src/robotcar.cc
    src/scan_caster.cc
    src/scene_grid.cc
    src/simulate.cc
    src/town.cc
    src/town_bend.cc
    src/town_blocks.cc
    src/town_facades.cc
    src/town_furniture.cc
    src/town_parking.cc
    src/traffic.cc
    src/traversal.cc
    src/traversal_traffic.cc
    src/traversal_writer.cc
    src/utm.cc
    src/vehicles.cc
    src/writers.cc
  PUBLIC_LINK steadymap::formats steadymap::converters Threads::Threads
  PRIVATE_LINK nlohmann_json::nlohmann_json)

# Developer tool (not a test): `sim_tool render DIR OUT.png` draws a simulated traversal from above,
# `sim_tool bench PRESET` times the simulator.
add_executable(sim_tool tools/sim_tool.cc)
target_link_libraries(sim_tool PRIVATE steadymap::simulator)
steadymap_target_options(sim_tool)
