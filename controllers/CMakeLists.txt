# Whole-vehicle baseline controllers (docs/baselines.md): a self-contained numerical library over
# core's plant and reference, used by the controller plugins `tvlqr` and `nmpc`.
#   common  the full N-trailer model with exact Jacobians, RK4 sensitivities, the feasible full
#           reference (q_t, u_t) by flatness, the discrete Riccati recursion, a local test loop
#   tvlqr   time-varying LQR along q_t
#   nmpc    multiple-shooting NMPC: real-time iteration with an interior-point QP (condensed dense, or
#           stage-wise by a Riccati recursion); Ipopt path
add_library(ntrailer_baselines STATIC
  common/src/discretization.cpp
  common/src/full_model.cpp
  common/src/full_reference.cpp
  common/src/off_axle_reference.cpp
  common/src/reference_lq.cpp
  common/src/riccati.cpp
  nmpc/interior_point.cpp
  nmpc/nmpc.cpp
  nmpc/ocp.cpp
  nmpc/ocp_qp.cpp
  nmpc/qp.cpp
  nmpc/sqp.cpp
  nmpc/stage_qp.cpp
  tvlqr/tvlqr.cpp)
target_include_directories(ntrailer_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_baselines PUBLIC ntrailer::core)
ntrailer_precompile_headers(ntrailer_baselines <Eigen/Dense>)

# The converged reference solver: the only target linking Ipopt (pkg-config ipopt, coinor-libipopt-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(ntrailer_baselines_ipopt STATIC nmpc/ipopt_ocp.cpp)
target_link_libraries(ntrailer_baselines_ipopt PUBLIC ntrailer_baselines PRIVATE PkgConfig::IPOPT)

# The plugin kind "controller" (ntrailer/kinds/controller.hpp), installed with the SDK.
add_library(ntrailer_controller_sdk INTERFACE)
target_include_directories(ntrailer_controller_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(DIRECTORY sdk/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The controller plugins, once core has the whole-vehicle Controller interface (ntrailer/controller.hpp).
if(EXISTS ${PROJECT_SOURCE_DIR}/core/include/ntrailer/controller.hpp)
  ntrailer_add_plugin(controller tvlqr tvlqr/plugin.cpp)
  target_link_libraries(ntrailer_controller_tvlqr PRIVATE ntrailer_baselines ntrailer_controller_sdk)
  ntrailer_add_plugin(controller nmpc nmpc/plugin.cpp)
  target_link_libraries(ntrailer_controller_nmpc PRIVATE ntrailer_baselines_ipopt ntrailer_controller_sdk)
  set_target_properties(ntrailer_controller_tvlqr ntrailer_controller_nmpc PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${NTRAILER_PLUGIN_OUTPUT_DIR})
endif()

# The closed-loop table of docs/baselines.md (run by hand: build/bin/baselines_table).
add_executable(baselines_table tools/baselines_table.cpp)
target_link_libraries(baselines_table PRIVATE ntrailer_baselines_ipopt)

if(NTRAILER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ntrailer_baselines_tests
    test/test_full_model.cpp
    test/test_nmpc.cpp
    test/test_nmpc_start.cpp
    test/test_nmpc_limits_off.cpp
    test/test_ipopt.cpp
    test/test_qp.cpp
    test/test_qp_accuracy.cpp
    test/qp_reference.cpp
    test/test_stage_qp.cpp
    test/test_tvlqr.cpp)
  target_link_libraries(ntrailer_baselines_tests PRIVATE ntrailer_baselines_ipopt GTest::gtest_main)
  ntrailer_precompile_headers(ntrailer_baselines_tests <gtest/gtest.h> <Eigen/Dense>)
  ntrailer_no_unity(test/test_qp.cpp test/test_stage_qp.cpp)  # unity builds (CMakeLists.txt): kInf as test_ipopt.cpp
  gtest_discover_tests(ntrailer_baselines_tests PROPERTIES LABELS "unit;baselines" DISCOVERY_TIMEOUT 30)

  # Controller conformance (tests/conformance/controller_conformance.cpp): one binary run against
  # every controller plugin (targets collected by ntrailer_add_plugin) as conformance.controller.<name>.
  add_executable(controller_conformance ${PROJECT_SOURCE_DIR}/tests/conformance/controller_conformance.cpp)
  target_link_libraries(controller_conformance PRIVATE ntrailer_conformance_common ntrailer_plugins ntrailer_controller_sdk
                        ntrailer_config GTest::gtest Threads::Threads)
  get_property(_ctl_conformance_targets GLOBAL PROPERTY NTRAILER_controller_PLUGINS)
  foreach(_ctl_target IN LISTS _ctl_conformance_targets)
    string(REGEX REPLACE "^ntrailer_controller_" "" _ctl_name "${_ctl_target}")
    add_test(NAME conformance.controller.${_ctl_name} COMMAND controller_conformance --plugin $<TARGET_FILE:${_ctl_target}>)
    set_tests_properties(conformance.controller.${_ctl_name} PROPERTIES LABELS "conformance;baselines" TIMEOUT 120)
    add_dependencies(controller_conformance ${_ctl_target})
  endforeach()
  # The built-in cascade as configs/paper/sim2.yaml configures it (--builtin: the kind-specific checks).
  add_test(NAME conformance.controller.cascade
           COMMAND controller_conformance --builtin cascade --config ${PROJECT_SOURCE_DIR}/configs/paper/sim2.yaml)
  set_tests_properties(conformance.controller.cascade PROPERTIES LABELS "conformance;baselines" TIMEOUT 120)
  install(TARGETS controller_conformance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # for out-of-tree authors

  # `compare` with whole-vehicle controllers (a run without tracker or estimators): every run is
  # simulated (exit 0; 3 when one crashed, as it did while resume_key read the absent tracker).
  # It starts from an empty --out each time: a folder left by an earlier build would be resumed
  # (nothing simulated) or, after a results-schema change, refused.
  add_test(NAME cli.compare_baselines
           COMMAND sh -c "rm -rf \"$2\" && exec \"$1\" compare \"$3\" \"$4\" --set horizon=1 --no-plot -j 2 --out \"$2\""
                   sh $<TARGET_FILE:ntrailer> ${CMAKE_CURRENT_BINARY_DIR}/compare_baselines
                   ${PROJECT_SOURCE_DIR}/configs/baselines/sim2-tvlqr-near.yaml
                   ${PROJECT_SOURCE_DIR}/configs/baselines/sim2-nmpc.yaml)
  set_tests_properties(cli.compare_baselines PROPERTIES LABELS "cli;baselines" TIMEOUT 120)

  if(TARGET ntrailer_controller_nmpc)
    add_executable(ntrailer_controller_plugin_tests
      test/test_controller_plugins.cpp
      test/test_nmpc_start_params.cpp
      test/test_gear_change.cpp)
    target_link_libraries(ntrailer_controller_plugin_tests PRIVATE ntrailer_config ntrailer_baselines ntrailer_controller_sdk GTest::gtest_main)
    target_include_directories(ntrailer_controller_plugin_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(ntrailer_controller_plugin_tests PRIVATE NTRAILER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(ntrailer_controller_plugin_tests ntrailer_controller_nmpc ntrailer_controller_tvlqr)
    gtest_discover_tests(ntrailer_controller_plugin_tests PROPERTIES LABELS "unit;baselines" DISCOVERY_TIMEOUT 30)
  endif()
endif()
