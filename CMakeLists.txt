cmake_minimum_required(VERSION 3.18)
project(steadymap VERSION 0.1.0 LANGUAGES C CXX)

# steadymap: static-only NDT-OM lidar maps and an NDT-MCL localizer (see README.md, docs/).
# The build type is the caller's choice; scripts/ build RelWithDebInfo.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(STEADYMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STEADYMAP_WERROR "Treat warnings of the project's own targets as errors" ON)
option(STEADYMAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STEADYMAP_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(STEADYMAP_LOCALIZER_ONLY "Build only formats + localizer (what embedding projects need)" OFF)
option(STEADYMAP_BUILD_PYTHON "Build the Python module (pybind11) when pybind11 is installed" ON)
set(STEADYMAP_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module and its tests (Debian's, with numpy)")

include(cmake/Ccache.cmake)
include(cmake/ProjectWarnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Library.cmake)

# Dependencies, all from Debian packages.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
# The imported target (CMake >= 3.19), so that the installed package names hdf5::hdf5 instead of
# this machine's library paths.
if(TARGET hdf5::hdf5)
  set(STEADYMAP_HDF5_LIBRARIES hdf5::hdf5)
else()
  set(STEADYMAP_HDF5_LIBRARIES ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
endif()
find_package(Threads REQUIRED)
if(NOT STEADYMAP_LOCALIZER_ONLY)
  find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search segmentation sample_consensus filters registration)
  find_package(octomap REQUIRED)
  find_package(Ceres REQUIRED)
  find_package(Boost REQUIRED COMPONENTS serialization)
  find_package(PNG REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(TBB REQUIRED)
endif()

# The pipeline, in data-flow order. STEADYMAP_MODULES restricts the build to some modules (and their
# tests and CLI commands), e.g. -DSTEADYMAP_MODULES="converters;inspectors" for a quick inner loop.
# pipeline/ wires the others together: it is built when the modules it needs are.
set(STEADYMAP_ALL_MODULES converters simulator mapper localizer inspectors pipeline experiment)
set(STEADYMAP_MODULE_NEEDS_pipeline converters mapper localizer inspectors)
set(STEADYMAP_MODULE_NEEDS_experiment inspectors)
set(STEADYMAP_MODULES "${STEADYMAP_ALL_MODULES}" CACHE STRING "Modules to build (formats is always built)")
# A build folder configured before pipeline/ existed holds the old default: it follows the new one.
if(STEADYMAP_MODULES STREQUAL "converters;simulator;mapper;localizer;inspectors")
  set(STEADYMAP_MODULES "${STEADYMAP_ALL_MODULES}" CACHE STRING "Modules to build (formats is always built)" FORCE)
endif()
if(STEADYMAP_LOCALIZER_ONLY)
  set(STEADYMAP_MODULES localizer)
endif()
add_subdirectory(formats)
set(STEADYMAP_ENABLED_MODULES "")
foreach(module ${STEADYMAP_ALL_MODULES})
  set(needs_met TRUE)
  foreach(needed ${STEADYMAP_MODULE_NEEDS_${module}})
    if(NOT needed IN_LIST STEADYMAP_ENABLED_MODULES)
      set(needs_met FALSE)
    endif()
  endforeach()
  if(module IN_LIST STEADYMAP_MODULES AND needs_met AND EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    list(APPEND STEADYMAP_ENABLED_MODULES ${module})
  endif()
endforeach()
if(NOT STEADYMAP_LOCALIZER_ONLY)
  add_subdirectory(apps)
endif()

# The toy world (tests/support/) is shared by the localizer tests and bench_localization.
if((STEADYMAP_BUILD_TESTS OR STEADYMAP_BUILD_BENCH) AND NOT STEADYMAP_LOCALIZER_ONLY)
  add_subdirectory(tests/support)
endif()
if(STEADYMAP_BUILD_TESTS AND NOT STEADYMAP_LOCALIZER_ONLY)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(STEADYMAP_BUILD_BENCH AND NOT STEADYMAP_LOCALIZER_ONLY AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The Python module (after the tests: it adds its own) needs the map builder and the localize target (pipeline/).
if(STEADYMAP_BUILD_PYTHON AND TARGET steadymap_ndt_om AND TARGET steadymap_localize)
  # pybind11 finds Python through FindPython: its hint is Python_EXECUTABLE (Python3_EXECUTABLE is
  # FindPython3's), found here first so that pybind11 builds for this interpreter and not for the
  # first python3 on PATH.
  set(Python_EXECUTABLE ${STEADYMAP_PYTHON} CACHE FILEPATH "Python interpreter the module is built for" FORCE)
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 not found (Debian: pybind11-dev python3-pybind11 python3-dev): no Python module")
  endif()
endif()

include(cmake/Install.cmake)
