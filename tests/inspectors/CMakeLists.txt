add_test(NAME inspect_cli
  COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DWRITER_SAMPLE=$<TARGET_FILE:write_sample_archive>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/inspect_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/inspect_cli.cmake)
steadymap_add_test(inspectors_tests
  SOURCES evaluation_test.cc realism_test.cc realism_bins_test.cc realism_gt_test.cc verify_test.cc
  LIBS steadymap_inspectors)
target_include_directories(inspectors_tests SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(inspectors_tests PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})

# diff, render and the exports: results read back by PCL, OctoMap, libpng and h5py.
steadymap_add_test(inspectors_io_tests
  SOURCES diff_test.cc render_test.cc export_test.cc
  LIBS steadymap_exporters PNG::PNG octomap ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
target_include_directories(inspectors_io_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
set_source_files_properties(export_test.cc PROPERTIES COMPILE_OPTIONS "-Wno-pedantic")
add_test(NAME inspectors_io_cli
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/io_cli_test.py $<TARGET_FILE:steadymap>
          $<TARGET_FILE:write_sample_archive> ${CMAKE_CURRENT_BINARY_DIR}/io_cli)

# steadymap realism: real SemanticKITTI scans against a simulated test traversal (needs
# the CLI's simulate, so not in builds without the simulator, e.g. the sanitizer build).
if(TARGET steadymap_simulator AND TARGET steadymap)
  add_test(NAME inspectors_realism_cli
    COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/realism_cli_test.py $<TARGET_FILE:steadymap>
            ${STEADYMAP_SHARED_DATA} ${CMAKE_CURRENT_BINARY_DIR}/realism_cli)
endif()
