# A tiny project outside the steadymap tree that embeds the localizer, as users would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<steadymap install prefix> && cmake --build build
#   ./build/localizer_consumer [MAP.h5]
cmake_minimum_required(VERSION 3.18)
project(localizer_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(steadymap 0.1 REQUIRED)
add_executable(localizer_consumer main.cc)
target_link_libraries(localizer_consumer PRIVATE steadymap::localizer)
