# inspectors: inspect, diff, render, export, evaluate; realism (scan statistics, real vs simulated;
# scans through the converters' readers). Reads archives through formats; diff, render
# (PNG through converters/png.h), inspect's dataset sizes and the PLY / beluga exports (HDF5 through
# formats/detail/hdf5_util.h; PLY / PCD through converters/point_sink.h).
steadymap_add_library(inspectors
  SOURCES
    src/diff.cc
    src/diff_report.cc
    src/evaluation.cc
    src/export_beluga.cc
    src/export_cells.cc
    src/export_ellipsoids.cc
    src/inspect.cc
    src/isolate.cc
    src/realism.cc
    src/realism_format.cc
    src/realism_gt.cc
    src/realism_input.cc
    src/realism_report.cc
    src/render.cc
    src/render_caption.cc
    src/render_font.cc
    src/render_image.cc
    src/render_raster.cc
    src/verify.cc
  PUBLIC_LINK steadymap::formats steadymap::converters
  PRIVATE_LINK nlohmann_json::nlohmann_json Threads::Threads ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
target_include_directories(steadymap_inspectors SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

# steadymap_exporters: the export that needs OctoMap (.bt), kept out of steadymap_inspectors so that
# its users never compile or link OctoMap. (PCL stays in the converters' one PCD unit.)
steadymap_add_library(exporters
  SOURCES src/export_octomap.cc src/exporters.cc
  PUBLIC_LINK steadymap_inspectors
  PRIVATE_LINK octomap)
