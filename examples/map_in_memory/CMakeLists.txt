# A tiny project outside the steadymap tree that builds a map from its own clouds and localises in
# it, all in memory (no file is written or read):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<steadymap install prefix> && cmake --build build
#   ./build/map_in_memory
cmake_minimum_required(VERSION 3.18)
project(map_in_memory LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(steadymap 0.1 REQUIRED)
add_executable(map_in_memory main.cc)
target_link_libraries(map_in_memory PRIVATE steadymap::ndt_om steadymap::localizer)
