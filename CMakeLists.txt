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
# libFuzzer harnesses (tests/fuzz, docs/reliability.md): everything instrumented with
# -fsanitize=address,undefined; needs CMAKE_CXX_COMPILER=clang++. Run tools/fuzz.sh.
# The fuzzers' coverage instrumentation (-fsanitize=fuzzer-no-link), NTRAILER_FUZZ_COVERAGE: "all"
# targets (build-fuzz/), or only the "inputs" ones, the libraries that read the harnesses' inputs
# (tests/fuzz/CMakeLists.txt): tools/sanitize.sh's build, whose test suite it would slow 1.3-2x.
option(NTRAILER_BUILD_FUZZERS "Build the libFuzzer harnesses (clang++ only)" OFF)
set(NTRAILER_FUZZ_COVERAGE all CACHE STRING "With NTRAILER_BUILD_FUZZERS: coverage instrumentation of all targets or of the input libraries only (all|inputs)")
set_property(CACHE NTRAILER_FUZZ_COVERAGE PROPERTY STRINGS all inputs)
if(NTRAILER_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NTRAILER_BUILD_FUZZERS needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  if(NOT NTRAILER_FUZZ_COVERAGE MATCHES "^(all|inputs)$")
    message(FATAL_ERROR "NTRAILER_FUZZ_COVERAGE is '${NTRAILER_FUZZ_COVERAGE}': all or inputs")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(NTRAILER_FUZZ_COVERAGE STREQUAL "all")
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# Start-up (docs/performance.md, "End to end"): fewer libraries and symbol look-ups when a process
# starts. --as-needed drops libraries nothing uses, -O1 optimises the symbol hash tables, and our two
# shared libraries bind their own functions at link time (-Bsymbolic-functions: nothing interposes
# them), so the dynamic loader resolves fewer symbols.
add_link_options(LINKER:-O1 LINKER:--as-needed)
set(NTRAILER_SHARED_LINK_OPTIONS LINKER:-Bsymbolic-functions)

# Precompiled headers (docs/reliability.md, "Build time"): the big targets parse their heaviest
# third-party headers (GoogleTest, Eigen, Boost, yaml-cpp, nlohmann/json) once per target instead of
# once per file. Only without a compiler launcher: ccache cannot cache a compile that uses a
# precompiled header, so a developer's ccache build keeps plain compiles (and its cache hits).
option(NTRAILER_PCH "Precompile heavy third-party headers (ignored with a compiler launcher such as ccache)" ON)
function(ntrailer_precompile_headers target)
  if(NTRAILER_PCH AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# Unity builds (docs/reliability.md, "Build time: unity builds"): each target's files are compiled
# in batches of 8 (CMake's UNITY_BUILD), so that the headers and the inline and template code they
# share are parsed and compiled once per batch instead of once per file. Like the precompiled
# headers, only without a compiler launcher by default (a developer's ccache build keeps one compile
# per file, so an edit recompiles one file and not its batch); -DNTRAILER_UNITY=ON forces it there.
# A file whose file-local names clash with another file's of its batch is kept out of the batches
# with ntrailer_no_unity(FILE...); files with their own compile options are kept out by CMake.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(ntrailer_unity_default OFF)
else()
  set(ntrailer_unity_default ON)
endif()
option(NTRAILER_UNITY "Unity builds (batches of 8 files per target); off by default with a compiler launcher" ${ntrailer_unity_default})
set(CMAKE_UNITY_BUILD ${NTRAILER_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
function(ntrailer_no_unity)
  set_source_files_properties(${ARGN} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endfunction()

add_subdirectory(core)
add_subdirectory(plugins)
include(plugins/cmake/NtrailerPlugin.cmake)
set(NTRAILER_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/ntrailer/plugins)
add_subdirectory(trackers)
add_subdirectory(references)
add_subdirectory(differentiators)
add_subdirectory(app)
add_subdirectory(python)  # the Python module (option NTRAILER_BUILD_PYTHON, ON when pybind11 is found)
if(NTRAILER_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(NTRAILER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(controllers)
