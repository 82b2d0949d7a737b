# steadymap_test_support: the toy world (toy_world.h) of the localizer tests and of
# bench_localization, a small library so that neither compiles the other's sources.
add_library(steadymap_test_support STATIC toy_world.cc)
target_link_libraries(steadymap_test_support PUBLIC steadymap::formats)
target_include_directories(steadymap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
steadymap_target_options(steadymap_test_support)
