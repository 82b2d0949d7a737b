# Localizer tests: unit tests of the pieces and end-to-end runs on the toy world (toy_world.h).
add_library(localizer_toy_world STATIC toy_world.cc)
target_link_libraries(localizer_toy_world PUBLIC steadymap::formats)
target_include_directories(localizer_toy_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
steadymap_target_options(localizer_toy_world)

steadymap_add_test(localizer_tests
  SOURCES
    map_view_byte_flip_test.cc
    map_view_test.cc
    measurement_model_test.cc
    motion_model_test.cc
    ndt_mcl_edge_test.cc
    ndt_mcl_test.cc
    particles_test.cc
    pose_refinement_test.cc
    scan_ndt_test.cc
    status_tracker_test.cc
    toy_scenario.cc
  LIBS steadymap::localizer localizer_toy_world)
# White-box tests of the private pieces (motion model, measurement model, particles, random streams).
target_include_directories(localizer_tests PRIVATE ${PROJECT_SOURCE_DIR}/localizer/src)

# The installed, exported target works for a project outside the tree (find_package(steadymap)).
find_program(STEADYMAP_CCACHE ccache)
add_test(NAME localizer_consumer_install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_install -DCXX=${CMAKE_CXX_COMPILER}
          -DLAUNCHER=${STEADYMAP_CCACHE} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_install.cmake)
set_tests_properties(localizer_consumer_install PROPERTIES TIMEOUT 300)

# `steadymap localize` end to end on the tiny preset (about 45 s): needs the whole pipeline.
set(localize_cli_modules converters simulator mapper inspectors)
set(localize_cli_ok TRUE)
foreach(m ${localize_cli_modules})
  if(NOT m IN_LIST STEADYMAP_ENABLED_MODULES)
    set(localize_cli_ok FALSE)
  endif()
endforeach()
if(localize_cli_ok AND TARGET steadymap)
  add_test(NAME localizer_localize_cli
    COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/localize_cli
            -P ${CMAKE_CURRENT_SOURCE_DIR}/localize_cli.cmake)
  set_tests_properties(localizer_localize_cli PROPERTIES TIMEOUT 600)
endif()
