# inspectors: inspect, diff, render, evaluate, experiment reports. Reads archives through formats.
add_library(steadymap_inspectors
  src/evaluation.cc
  src/experiment.cc
  src/experiment_report.cc
  src/experiment_runner.cc
  src/inspect.cc
  src/isolate.cc
  src/verify.cc)
target_include_directories(steadymap_inspectors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(steadymap_inspectors PUBLIC steadymap::formats PRIVATE nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
target_compile_definitions(steadymap_inspectors PRIVATE
  STEADYMAP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_experiment.py")
steadymap_target_options(steadymap_inspectors)

# diff, render (PNG via libpng), inspect's dataset sizes and the PLY / beluga exports (HDF5).
target_sources(steadymap_inspectors PRIVATE
  src/diff.cc src/diff_report.cc src/export_beluga.cc src/export_cells.cc src/export_ply.cc
  src/render.cc src/render_caption.cc src/render_font.cc src/render_image.cc src/render_raster.cc)
target_include_directories(steadymap_inspectors SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(steadymap_inspectors PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} PNG::PNG)

# steadymap_exporters: the exports that need PCL (PCD header) or OctoMap (.bt), kept out of
# steadymap_inspectors so that its users never compile or link PCL / OctoMap.
add_library(steadymap_exporters src/export_octomap.cc src/export_pcd.cc src/exporters.cc)
add_library(steadymap::exporters ALIAS steadymap_exporters)
target_link_libraries(steadymap_exporters PUBLIC steadymap_inspectors PRIVATE ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES} octomap)
target_include_directories(steadymap_exporters SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
set_source_files_properties(src/export_pcd.cc PROPERTIES COMPILE_OPTIONS "-Wno-pedantic")
steadymap_target_options(steadymap_exporters)
