# steadymap_add_library(<name> SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# One module library: target steadymap_<name>, alias steadymap::<name>, export name <name>, public
# headers in <current dir>/include (installed as include/), warnings and sanitizers of the project.
function(steadymap_add_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(target steadymap_${name})
  add_library(${target} ${L_SOURCES})
  add_library(steadymap::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC_LINK} PRIVATE ${L_PRIVATE_LINK})
  steadymap_target_options(${target})
endfunction()
