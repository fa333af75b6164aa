# Google Benchmark programs (docs/performance.md). Not registered with ctest: run them with
#   cmake --build build --target bench
# which runs ntrailer_bench with 5 repetitions and reports the aggregates (mean, median, stddev, cv).
# tests/bench/analyse.py summarises a JSON output (medians, Sim1 ratios, step cost vs N fit).
find_package(benchmark REQUIRED)

add_executable(ntrailer_bench
  controller_bench.cpp
  sim1_bench.cpp
  estimator_bench.cpp
  plugins_bench.cpp
  baselines_bench.cpp
  swept_bench.cpp
)
target_link_libraries(ntrailer_bench PRIVATE ntrailer_results ntrailer_baselines_ipopt benchmark::benchmark_main Threads::Threads)
target_compile_definitions(ntrailer_bench PRIVATE
  NTRAILER_SIM1_CONFIG="${PROJECT_SOURCE_DIR}/configs/paper/sim1.yaml"
  NTRAILER_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
set_target_properties(ntrailer_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# One compile per file (unity builds, CMakeLists.txt): its files share file-local names (sim1_reference(), registry()).
set_target_properties(ntrailer_bench PROPERTIES UNITY_BUILD OFF)

# The plugins the benchmarks load through PluginRegistry (build/lib/ntrailer/plugins).
get_property(_bench_trackers GLOBAL PROPERTY NTRAILER_tracker_PLUGINS)
get_property(_bench_estimators GLOBAL PROPERTY NTRAILER_estimator_PLUGINS)
foreach(plugin ${_bench_trackers} ${_bench_estimators})
  if(TARGET ${plugin})
    add_dependencies(ntrailer_bench ${plugin})
  endif()
endforeach()

# The plain Sim1 loop as a process of its own, without output: the floor of tests/bench/end_to_end.py.
add_executable(sim1_bare sim1_bare.cpp)
target_include_directories(sim1_bare PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
set_target_properties(sim1_bare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_custom_target(bench
  COMMAND $<TARGET_FILE:ntrailer_bench> --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
  DEPENDS ntrailer_bench
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  USES_TERMINAL
  COMMENT "Running ntrailer_bench (5 repetitions, aggregates; read the *_median rows)")
