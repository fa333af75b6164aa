cmake_minimum_required(VERSION 3.20)
project(ntrailer VERSION 0.1.0 DESCRIPTION "Tracking control of N-trailer vehicles: SCM cascade + pluggable LTPT" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# Relocatable: binaries find libntrailer_* in ../lib, plugins in <libdir>/ntrailer/plugins.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH "${PROJECT_BINARY_DIR}/lib")

option(NTRAILER_BUILD_TESTS "Build the tests" ON)
option(NTRAILER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(core)
add_subdirectory(plugins)
include(plugins/cmake/NtrailerPlugin.cmake)
set(NTRAILER_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/ntrailer/plugins)
add_subdirectory(trackers)
add_subdirectory(differentiators)
add_subdirectory(app)

if(NTRAILER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(controllers)
