# Use ccache when it is installed: rebuilds after a clean clone are then seconds, not minutes.
find_program(STEADYMAP_CCACHE ccache)
if(STEADYMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${STEADYMAP_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${STEADYMAP_CCACHE})
endif()
