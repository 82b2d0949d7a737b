# formats: the map archive (HDF5), TUM trajectories and the core types. Eigen + HDF5 only.
configure_file(src/version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc @ONLY)
steadymap_add_library(formats
  SOURCES
    src/archive.cc
    src/archive_compare.cc
    src/archive_metadata.cc
    src/archive_migrate.cc
    src/archive_open.cc
    src/archive_walk.cc
    src/atomic_file.cc
    src/cell_arrays.cc
    src/config_file.cc
    src/digest.cc
    src/dynamic_class.cc
    src/error.cc
    src/exclusive_lock.cc
    src/frame.cc
    src/ndt_map.cc
    src/output_guard.cc
    src/hdf5_format2.cc
    src/hdf5_util.cc
    src/interrupt.cc
    src/ndt_cell.cc
    src/pose.cc
    src/superblock.cc
    src/tum.cc
    ${CMAKE_CURRENT_BINARY_DIR}/version.cc
  PUBLIC_LINK Eigen3::Eigen
  PRIVATE_LINK ${STEADYMAP_HDF5_LIBRARIES})
target_include_directories(steadymap_formats SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
