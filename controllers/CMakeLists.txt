# Whole-vehicle baseline controllers (docs/baselines.md): a self-contained numerical library over
# core's plant and reference, used by the controller plugins `tvlqr` and `nmpc`.
#   common  the full N-trailer model with exact Jacobians, RK4 sensitivities, the feasible full
#           reference (q_t, u_t) by flatness, the discrete Riccati recursion, a local test loop
#   tvlqr   time-varying LQR along q_t
#   nmpc    multiple-shooting NMPC: real-time iteration with a dense interior-point QP; Ipopt path
add_library(ntrailer_baselines STATIC
  common/src/compute_time.cpp
  common/src/discretization.cpp
  common/src/full_model.cpp
  common/src/full_reference.cpp
  common/src/reference_lq.cpp
  common/src/riccati.cpp
  nmpc/nmpc.cpp
  nmpc/ocp.cpp
  nmpc/qp.cpp
  tvlqr/tvlqr.cpp)
target_include_directories(ntrailer_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_baselines PUBLIC ntrailer::core)

# The converged reference solver: the only target linking Ipopt (pkg-config ipopt, coinor-libipopt-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(ntrailer_baselines_ipopt STATIC nmpc/ipopt_ocp.cpp)
target_link_libraries(ntrailer_baselines_ipopt PUBLIC ntrailer_baselines PRIVATE PkgConfig::IPOPT)

if(NTRAILER_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(ntrailer_baselines_tests
    test/test_full_model.cpp
    test/test_nmpc.cpp
    test/test_ipopt.cpp
    test/test_qp.cpp
    test/test_tvlqr.cpp)
  target_link_libraries(ntrailer_baselines_tests PRIVATE ntrailer_baselines_ipopt GTest::gtest_main)
  gtest_discover_tests(ntrailer_baselines_tests PROPERTIES LABELS "unit;baselines" DISCOVERY_TIMEOUT 30)
endif()
