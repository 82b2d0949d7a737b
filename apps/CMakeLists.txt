# apps: the `steadymap` CLI. Subcommands only parse and dispatch to the module libraries.
# A module's commands live in commands/<module>_*.cc and are compiled in when the module is enabled;
# main.cc registers them under #ifdef STEADYMAP_WITH_<MODULE>.
set(command_sources "")
set(command_definitions "")
set(command_libraries "")
foreach(module ${STEADYMAP_ENABLED_MODULES})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/${module}_*.cc)
  list(APPEND command_sources ${sources})
  string(TOUPPER ${module} upper)
  list(APPEND command_definitions STEADYMAP_WITH_${upper})
  if(TARGET steadymap_${module})  # mapper/ is two libraries, both linked through pipeline
    list(APPEND command_libraries steadymap_${module})
  endif()
endforeach()
add_executable(steadymap main.cc command_line.cc output_roles.cc progress.cc quiet.cc usage.cc ${command_sources})
target_compile_definitions(steadymap PRIVATE ${command_definitions})
target_include_directories(steadymap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(steadymap PRIVATE steadymap::formats ${command_libraries} CLI11::CLI11
                                        nlohmann_json::nlohmann_json Threads::Threads)
# Optional companions of a module (PCL / OctoMap based exporters of inspectors).
if(TARGET steadymap_exporters)
  target_link_libraries(steadymap PRIVATE steadymap_exporters)
endif()
steadymap_target_options(steadymap)
