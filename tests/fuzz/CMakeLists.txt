# Fuzz harnesses (one LLVMFuzzerTestOneInput per reader, see README.md).
#  - Always: fuzz_replay_<name> (normal compiler) + ctest `fuzz_replay.<name>`, which feeds every seed
#    and crash reproducer in corpus/<name>/ to the harness.
#  - With -DSTEADYMAP_FUZZ=ON (clang++ only): fuzz_<name>, the libFuzzer binaries, built with
#    -fsanitize=fuzzer,address,undefined. run_fuzzers.sh configures such a build (build-fuzz-clang).
option(STEADYMAP_FUZZ "Build the libFuzzer harnesses in tests/fuzz (requires clang++)" OFF)
if(STEADYMAP_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STEADYMAP_FUZZ=ON requires CMAKE_CXX_COMPILER=clang++ (found ${CMAKE_CXX_COMPILER_ID})")
endif()
set(STEADYMAP_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# steadymap_add_fuzz(<name> LIBS ... [SOURCES extra.cc ...]): harness <name>_fuzz.cc.
function(steadymap_add_fuzz name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_replay_${name} replay_main.cc ${name}_fuzz.cc ${F_SOURCES})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${F_LIBS})
  target_include_directories(fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  steadymap_target_options(fuzz_replay_${name})
  add_test(NAME fuzz_replay.${name} COMMAND fuzz_replay_${name} ${STEADYMAP_FUZZ_CORPUS}/${name})
  set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
  if(STEADYMAP_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cc ${F_SOURCES})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    steadymap_target_options(fuzz_${name})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endfunction()

steadymap_add_fuzz(tum LIBS steadymap::formats)
steadymap_add_fuzz(archive LIBS steadymap::formats)
foreach(name velodyne_bin velodyne_png timestamps ins_csv gps_csv radar_odometry vo_csv extrinsics
             semantickitti_bin semantickitti_label)
  steadymap_add_fuzz(${name} LIBS steadymap::converters)
endforeach()
if("experiment" IN_LIST STEADYMAP_ENABLED_MODULES)
  steadymap_add_fuzz(experiment_config LIBS steadymap::experiment)
endif()
# The partition's label table and the config files of build and localize (pipeline).
if("mapper" IN_LIST STEADYMAP_ENABLED_MODULES)
  steadymap_add_fuzz(label_table LIBS steadymap::partition)
endif()
if("pipeline" IN_LIST STEADYMAP_ENABLED_MODULES)
  steadymap_add_fuzz(mapper_config LIBS steadymap::pipeline)
  steadymap_add_fuzz(localize_config LIBS steadymap::pipeline)
endif()

# The libhdf5 findings corrupted the same way in a format-2 archive are clean errors;
# with --isolate the CLI turns the format-1 crashes (and hangs) into exit 2.
steadymap_add_test(fuzz_archive_findings_tests SOURCES archive_findings_test.cc LIBS steadymap::formats)
target_include_directories(fuzz_archive_findings_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(fuzz_archive_findings_tests PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
if("inspectors" IN_LIST STEADYMAP_ENABLED_MODULES)
  add_test(NAME fuzz_findings_isolate_cli
    COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/isolate_cli_test.py $<TARGET_FILE:steadymap>
            ${CMAKE_CURRENT_SOURCE_DIR}/findings/archive)
  set_tests_properties(fuzz_findings_isolate_cli PROPERTIES TIMEOUT 300)
endif()

# Limits: absurd sizes refused early, with a message.
steadymap_add_test(fuzz_limits_tests SOURCES limits_test.cc LIBS steadymap::converters)
target_include_directories(fuzz_limits_tests PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(fuzz_limits_tests PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})

# The archive seed generator (run by hand; its output is corpus/archive/small_v2.h5).
add_executable(fuzz_make_archive_seed make_archive_seed.cc)
target_link_libraries(fuzz_make_archive_seed PRIVATE steadymap::formats)
target_include_directories(fuzz_make_archive_seed PRIVATE ${PROJECT_SOURCE_DIR}/tests)
steadymap_target_options(fuzz_make_archive_seed)
