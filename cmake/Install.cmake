# Installs what embedding projects need: formats + localizer, as find_package(steadymap) →
# steadymap::formats, steadymap::localizer.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_steadymap_export_targets steadymap_formats)
if(TARGET steadymap_localizer)
  list(APPEND _steadymap_export_targets steadymap_localizer)
endif()
install(TARGETS ${_steadymap_export_targets} EXPORT steadymapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY formats/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET steadymap_localizer)
  install(DIRECTORY localizer/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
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
