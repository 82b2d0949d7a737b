# Use ccache when it is installed: rebuilds after a clean clone are then seconds, not minutes.
# CCACHE_BASEDIR + NOHASHDIR make paths relative to the source tree, so that clones at other paths
# (a CI checkout, /work/fresh) hit the cache of this one.
find_program(STEADYMAP_CCACHE ccache)
if(STEADYMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${STEADYMAP_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()
