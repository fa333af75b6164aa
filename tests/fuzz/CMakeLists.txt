# libFuzzer harnesses (NTRAILER_BUILD_FUZZERS=ON with clang++; run them with tools/fuzz.sh).
# Each links -fsanitize=fuzzer,address,undefined; the whole build is instrumented (top-level
# CMakeLists.txt). The plugins are built with them: the config harness loads them.
get_property(_fuzz_trackers GLOBAL PROPERTY NTRAILER_tracker_PLUGINS)
get_property(_fuzz_estimators GLOBAL PROPERTY NTRAILER_estimator_PLUGINS)

add_executable(fuzz_config config_fuzzer.cpp)
target_link_libraries(fuzz_config PRIVATE ntrailer_config)

add_executable(fuzz_sweep sweep_fuzzer.cpp)
target_compile_definitions(fuzz_sweep PRIVATE NTRAILER_FUZZ_BASE_CONFIG="${PROJECT_SOURCE_DIR}/configs/paper/sim2.yaml")
if(EXISTS ${PROJECT_SOURCE_DIR}/app/batch/sweep_spec.hpp)
  target_link_libraries(fuzz_sweep PRIVATE ntrailer_batch)
else()  # read_sweep still inside app/commands/sweep.cpp, which the harness includes
  target_include_directories(fuzz_sweep PRIVATE ${PROJECT_SOURCE_DIR}/app/commands)
  target_link_libraries(fuzz_sweep PRIVATE ntrailer_commands)
endif()

foreach(f fuzz_config fuzz_sweep)
  target_link_options(${f} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${f} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(p ${_fuzz_trackers} ${_fuzz_estimators})
    add_dependencies(${f} ${p})
  endforeach()
endforeach()
add_custom_target(fuzzers DEPENDS fuzz_config fuzz_sweep)

# NTRAILER_FUZZ_COVERAGE=inputs (tools/sanitize.sh): the coverage instrumentation only in the
# harnesses and the libraries that read their inputs (the config loader and its schema, the plugin
# registry, the sweep reader's library), not in the simulation, the controllers or the tests.
if(NTRAILER_FUZZ_COVERAGE STREQUAL "inputs")
  foreach(t fuzz_config fuzz_sweep ntrailer_config ntrailer_plugins ntrailer_batch)
    if(TARGET ${t})
      target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endif()
