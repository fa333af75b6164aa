# libntrailer_core: the scalar types, plants, reference, SCM chain, controller and simulator.
add_library(ntrailer_core SHARED
  src/cascade_controller.cpp
  src/chord.cpp
  src/actuator.cpp
  src/compute_time.cpp
  src/controller.cpp
  src/cubic_spline.cpp
  src/edge_grid.cpp
  src/feasible_reference.cpp
  src/resting_chain.cpp
  src/footprint.cpp
  src/gain_design.cpp
  src/lane_cascade.cpp
  src/lane_math.cpp
  src/lane_simulation.cpp
  src/held_input_plant.cpp
  src/linearization.cpp
  src/loop_observers.cpp
  src/loop_state.cpp
  src/step_times.cpp
  src/parameters.cpp
  src/plant.cpp
  src/plant_segments.cpp
  src/path_reference.cpp
  src/path_clock.cpp
  src/quintic_spline.cpp
  src/plant_lanes.cpp
  src/reference.cpp
  src/unicycle_reference.cpp
  src/sampled_loop.cpp
  src/sampled_segments.cpp
  src/off_tracking.cpp
  src/input_metrics.cpp
  src/scenario_metrics.cpp
  src/simulator.cpp
  src/swept_grid.cpp
  src/swept_held.cpp
  src/swept_hull.cpp
  src/swept_monotone.cpp
  src/swept_path.cpp
  src/swept_region.cpp
  src/swept_star.cpp
  src/swept_union.cpp
  src/swept_width.cpp
  src/trace_gears.cpp
  src/trace_reference.cpp
  src/traced_path.cpp
  src/time_scaled_reference.cpp
  src/reference_governor.cpp)
add_library(ntrailer::core ALIAS ntrailer_core)
target_link_options(ntrailer_core PRIVATE ${NTRAILER_SHARED_LINK_OPTIONS})  # start-up: CMakeLists.txt
target_include_directories(ntrailer_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ntrailer_core PUBLIC Boost::headers Eigen3::Eigen)
# Boost.Geometry overlay without the integer rescaling of 1.74 (off by default in later Boost): the swept
# path's unions cost a fifth less (docs/performance.md, "Scenario metrics").
target_compile_definitions(ntrailer_core PRIVATE BOOST_GEOMETRY_NO_ROBUSTNESS)
# The swept path's union (swept_union.cpp): Clipper 6, Debian's libpolyclipping-dev (setup.sh).
find_path(POLYCLIPPING_INCLUDE_DIR polyclipping/clipper.hpp REQUIRED)
find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
target_include_directories(ntrailer_core PRIVATE ${POLYCLIPPING_INCLUDE_DIR})
target_link_libraries(ntrailer_core PRIVATE ${POLYCLIPPING_LIBRARY})
set_target_properties(ntrailer_core PROPERTIES EXPORT_NAME core)
# The SIMD-lane kernels (lane_scalar.hpp): AVX2 code behind a CPU check, sin/cos from libmvec. No
# -mfma: products and sums stay separately rounded as in the scalar kernel. The lanes' state
# (std::vector<Lane4>, Atan2cLanes) is made and destroyed in these units only: without -mavx2 GCC
# aligns a 32-byte vector at 16, so its new (aligned) and delete (not) would disagree (ASan:
# new-delete-type-mismatch when lane_simulation.cpp was built without it).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(src/plant_lanes.cpp src/lane_math.cpp src/lane_cascade.cpp src/lane_simulation.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2")
  target_link_libraries(ntrailer_core PRIVATE mvec)
endif()
install(TARGETS ntrailer_core EXPORT ntrailerTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
ntrailer_no_unity(src/unicycle_reference.cpp)  # unity builds (CMakeLists.txt): kNodes, kWeights as path_reference.cpp
ntrailer_no_unity(src/traced_path.cpp)  # unity builds: its file-local Box is a member type of TracedPath::Index (-Wsubobject-linkage outside the main file)
