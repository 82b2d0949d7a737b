# Installs what embedding projects need, as find_package(steadymap) →
#   steadymap::formats    the archive, the in-memory map (NdtMap), keys, poses (Eigen, HDF5)
#   steadymap::localizer  NdtMcl on an archive or a map in memory (formats, Eigen, HDF5, Threads)
#   steadymap::ndt_om     the map builder (MapBuilder: insert scans, finish, write) (formats, TBB)
#   steadymap::partition  the partition f_d (formats, yaml-cpp)
#   steadymap::localize   the localize config loader and the four methods' point filters
#                         (localizer, partition, yaml-cpp)
# and the CLI, its plot script and the Python module when they are built. A localizer-only build
# (STEADYMAP_LOCALIZER_ONLY) installs formats + localizer.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_steadymap_export_targets steadymap_formats)
set(_steadymap_header_dirs formats/include/)
foreach(_target localizer ndt_om partition localize)
  if(TARGET steadymap_${_target})
    list(APPEND _steadymap_export_targets steadymap_${_target})
  endif()
endforeach()
if(TARGET steadymap_localizer)
  list(APPEND _steadymap_header_dirs localizer/include/)
endif()
if(TARGET steadymap_ndt_om)
  list(APPEND _steadymap_header_dirs mapper/ndt_om/include/ mapper/partition/include/)
endif()
set(STEADYMAP_PACKAGE_HAS_MAPPER OFF)
if(TARGET steadymap_ndt_om)
  set(STEADYMAP_PACKAGE_HAS_MAPPER ON)
endif()
install(TARGETS ${_steadymap_export_targets} EXPORT steadymapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${_steadymap_header_dirs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET steadymap_localize)
  install(FILES pipeline/include/steadymap/pipeline/localize_config.h pipeline/include/steadymap/pipeline/localize_method.h
    pipeline/include/steadymap/pipeline/scan_config.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/steadymap/pipeline)
endif()
install(EXPORT steadymapTargets NAMESPACE steadymap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/steadymap)
configure_package_config_file(cmake/steadymapConfig.cmake.in ${PROJECT_BINARY_DIR}/steadymapConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/steadymap)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/steadymapConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/steadymapConfig.cmake ${PROJECT_BINARY_DIR}/steadymapConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/steadymap)
if(TARGET steadymap)
  install(TARGETS steadymap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
