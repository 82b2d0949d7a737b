steadymap_add_test(formats_tests
  SOURCES archive_test.cc archive_errors_test.cc archive_format2_test.cc exclusive_lock_test.cc frame_test.cc messages_test.cc
          ndt_cell_test.cc output_guard_test.cc pose_test.cc rng_test.cc tum_test.cc
  LIBS steadymap::formats)
target_include_directories(formats_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(formats_tests PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})

add_executable(write_sample_archive write_sample_archive.cc)
target_link_libraries(write_sample_archive PRIVATE steadymap::formats)
target_include_directories(write_sample_archive PRIVATE ${PROJECT_SOURCE_DIR}/tests)
steadymap_target_options(write_sample_archive)

add_test(NAME formats_h5py_interop
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/h5py_interop.py
          $<TARGET_FILE:write_sample_archive> ${CMAKE_CURRENT_BINARY_DIR}/h5py_interop)

# The config-table template (header only in formats) instantiated over yaml-cpp, as the modules use it.
if(TARGET yaml-cpp)
  steadymap_add_test(formats_config_table_tests SOURCES config_table_test.cc LIBS steadymap::formats yaml-cpp)
endif()
