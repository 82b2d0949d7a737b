# formats: split by job. core/: poses, keys, cells, the map in memory, errors, the one RNG;
# io/: the map archive (HDF5) and TUM trajectories; util/: atomic files, locks, interrupts, the
# output guard; config/: config files and tables. Eigen + HDF5 only.
configure_file(src/core/version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc @ONLY)
steadymap_add_library(formats
  SOURCES
    src/core/dynamic_class.cc
    src/core/error.cc
    src/core/frame.cc
    src/core/ndt_cell.cc
    src/core/map_parameters.cc
    src/core/ndt_map.cc
    src/core/pose.cc
    src/core/trajectory_metrics.cc
    src/io/archive.cc
    src/io/archive_compare.cc
    src/io/archive_metadata.cc
    src/io/archive_migrate.cc
    src/io/archive_open.cc
    src/io/archive_walk.cc
    src/io/cell_arrays.cc
    src/io/digest.cc
    src/io/hdf5_format2.cc
    src/io/hdf5_util.cc
    src/io/ndt_map_io.cc
    src/io/superblock.cc
    src/io/tum.cc
    src/util/atomic_file.cc
    src/util/exclusive_lock.cc
    src/util/interrupt.cc
    src/util/output_guard.cc
    src/config/config_file.cc
    ${CMAKE_CURRENT_BINARY_DIR}/version.cc
  PUBLIC_LINK Eigen3::Eigen
  PRIVATE_LINK ${STEADYMAP_HDF5_LIBRARIES})
target_include_directories(steadymap_formats SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
