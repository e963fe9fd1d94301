cmake_minimum_required(VERSION 3.22)
project(hyperslice VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HS_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(HS_WITH_GRAPHICS "Build render, demo and view (EGL, OpenGL, GLFW, Dear ImGui, libpng)" ON)

# One place for the warning flags every target of ours uses.
add_library(hs_warnings INTERFACE)
target_compile_options(hs_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

include(cmake/Dependencies.cmake)

add_subdirectory(kernels)
add_subdirectory(mesh)
add_subdirectory(host)
option(HS_FUZZ "Build the fuzz target tests/fuzz/fuzz_complex.cpp (clang, libFuzzer; scripts/fuzz.sh)" OFF)
if(HS_BUILD_TESTS)
  enable_testing()
endif()
if(HS_BUILD_TESTS OR HS_FUZZ)
  add_subdirectory(tests)
endif()
if(HS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
