# inspectors: inspect, diff, render, export, evaluate. Reads archives through formats.
add_library(steadymap_inspectors
  src/evaluation.cc
  src/inspect.cc)
target_include_directories(steadymap_inspectors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(steadymap_inspectors PUBLIC steadymap::formats steadymap::converters PRIVATE nlohmann_json::nlohmann_json)
steadymap_target_options(steadymap_inspectors)

# diff, render (PNG through converters/png.h), inspect's dataset sizes and the PLY / beluga exports
# (HDF5 through formats/detail/hdf5_util.h; PLY / PCD through converters/point_sink.h).
target_sources(steadymap_inspectors PRIVATE
  src/diff.cc src/diff_report.cc src/export_beluga.cc src/export_cells.cc
  src/render.cc src/render_caption.cc src/render_font.cc src/render_image.cc src/render_raster.cc)
target_include_directories(steadymap_inspectors SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(steadymap_inspectors PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})

# steadymap_exporters: the export that needs OctoMap (.bt), kept out of steadymap_inspectors so that
# its users never compile or link OctoMap. (PCL stays in the converters' one PCD unit.)
add_library(steadymap_exporters src/export_octomap.cc src/exporters.cc)
add_library(steadymap::exporters ALIAS steadymap_exporters)
target_link_libraries(steadymap_exporters PUBLIC steadymap_inspectors PRIVATE octomap)
steadymap_target_options(steadymap_exporters)
