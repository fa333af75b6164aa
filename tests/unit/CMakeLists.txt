# Unit tests (label: unit) and the test fixture plugins they load.
set(fixture_dir ${PROJECT_BINARY_DIR}/test-fixtures)
# Built by hand (not ntrailer_add_tracker): fixtures are neither installed nor conformance-tested.
add_library(ntrailer_tracker_throwing MODULE fixtures/throwing_tracker.cpp)
add_library(fixture_bad_version MODULE fixtures/bad_version.cpp)
add_library(fixture_not_a_plugin MODULE fixtures/not_a_plugin.cpp)
add_library(ntrailer_tracker_negative_state MODULE fixtures/negative_state.cpp)
foreach(t ntrailer_tracker_throwing fixture_bad_version fixture_not_a_plugin ntrailer_tracker_negative_state)
  target_link_libraries(${t} PRIVATE ntrailer::sdk)
  set_target_properties(${t} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${fixture_dir} CXX_VISIBILITY_PRESET hidden)
endforeach()

add_executable(ntrailer_unit_tests
  test_atan2c.cpp test_config.cpp test_faults.cpp test_jet.cpp test_kinematics.cpp test_paper.cpp
  test_config_schema.cpp test_lie_derivative.cpp test_linear.cpp test_plugins.cpp test_reference.cpp
  test_sampled_loop.cpp test_observers.cpp test_actuator.cpp test_loop_schedule.cpp
  test_startup_parsers.cpp
  test_scenario_metrics.cpp
  test_rk4_kernel.cpp
  test_path_reference.cpp
  test_resting_chain.cpp
  test_gear_change.cpp
  test_curved_cusp.cpp
  test_quintic_spline.cpp
  test_trace_reference.cpp
  test_plant_lanes.cpp
  test_lane_simulation.cpp
  test_governor.cpp
  test_traced_path.cpp
  test_edge_grid.cpp
  test_swept_width.cpp
  test_swept_hull.cpp
  test_swept_star.cpp
  test_swept_monotone.cpp
  test_swept_union.cpp
  )
target_link_libraries(ntrailer_unit_tests PRIVATE ntrailer_results GTest::gtest_main Threads::Threads)
ntrailer_precompile_headers(ntrailer_unit_tests <gtest/gtest.h> <boost/dll/shared_library.hpp>)
ntrailer_no_unity(test_observers.cpp test_resting_chain.cpp)  # unity builds (CMakeLists.txt): kSim2, s_path() as other files
add_dependencies(ntrailer_unit_tests ntrailer_tracker_throwing fixture_bad_version fixture_not_a_plugin
                 ntrailer_tracker_negative_state)
target_compile_definitions(ntrailer_unit_tests PRIVATE
  NTRAILER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NTRAILER_FIXTURE_DIR="${fixture_dir}"
  NTRAILER_FIXTURE_BAD_VERSION="$<TARGET_FILE:fixture_bad_version>"
  NTRAILER_FIXTURE_NOT_A_PLUGIN="$<TARGET_FILE:fixture_not_a_plugin>"
  NTRAILER_BUILTIN_VFO="$<TARGET_FILE:ntrailer_tracker_vfo>")
gtest_discover_tests(ntrailer_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# A toy third plugin kind, defined in the test tree only (tests/unit/toy_kind).
add_subdirectory(toy_kind)
