# Localizer tests: unit tests of the pieces and end-to-end runs on the toy world (tests/support/toy_world.h).
steadymap_add_test(localizer_tests
  SOURCES
    filter_phase_test.cc
    map_view_byte_flip_test.cc
    map_view_test.cc
    measurement_model_test.cc
    motion_model_test.cc
    ndt_mcl_edge_test.cc
    ndt_mcl_test.cc
    particles_test.cc
    pose_refinement_test.cc
    scan_ndt_test.cc
    score_kernel_test.cc
    status_tracker_test.cc
    toy_scenario.cc
  LIBS steadymap::localizer steadymap_test_support)
# White-box tests of the private pieces (motion model, measurement model, particles, random streams).
target_include_directories(localizer_tests PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)

# The installed, exported target works for a project outside the tree (find_package(steadymap)).
find_program(STEADYMAP_CCACHE ccache)
add_test(NAME localizer_consumer_install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_install -DCXX=${CMAKE_CXX_COMPILER}
          -DLAUNCHER=${STEADYMAP_CCACHE} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_install.cmake)
set_tests_properties(localizer_consumer_install PROPERTIES TIMEOUT 300)

