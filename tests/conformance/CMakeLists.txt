# conformance suites (one binary per plugin kind, run against every plugin library). The
# kind-independent checks (handshake, identity, parameter specs, construction) are in
# common_checks.cpp, compiled into every kind's binary; a new kind's suite adds its own file.
add_library(ntrailer_conformance_common OBJECT common_checks.cpp)
target_link_libraries(ntrailer_conformance_common PUBLIC ntrailer_plugins GTest::gtest)
target_include_directories(ntrailer_conformance_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# --- Tracker conformance ----------------------------------------------------------------------
# One GoogleTest binary, tracker_conformance --plugin <lib>, run once per in-tree tracker plugin
# (targets collected by ntrailer_add_tracker) as ctest conformance.tracker.<name>. Installed so
# that out-of-tree tracker authors can run it on their own library.
add_executable(tracker_conformance tracker_conformance.cpp)
target_link_libraries(tracker_conformance PRIVATE ntrailer_conformance_common ntrailer_plugins GTest::gtest Threads::Threads)
get_property(_trk_conformance_targets GLOBAL PROPERTY NTRAILER_tracker_PLUGINS)
foreach(_trk_target IN LISTS _trk_conformance_targets)
  string(REGEX REPLACE "^ntrailer_tracker_" "" _trk_name "${_trk_target}")
  add_test(NAME conformance.tracker.${_trk_name}
           COMMAND tracker_conformance --plugin $<TARGET_FILE:${_trk_target}>)
  set_tests_properties(conformance.tracker.${_trk_name} PROPERTIES LABELS conformance TIMEOUT 120)
  add_dependencies(tracker_conformance ${_trk_target})  # building the suite builds what it tests
endforeach()
install(TARGETS tracker_conformance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# --- end of tracker conformance ---------------------------------------------------------------

# --- Estimator conformance --------------------------------------------------------------------
# One GoogleTest binary, estimator_conformance --plugin <lib> [--param NAME=VALUE]... [--h H],
# run against every in-tree estimator plugin (targets collected by ntrailer_add_estimator).
# A plugin with a configuration list _est_configs_<name> gets one ctest entry per configuration,
# conformance.estimator.<name>.<config>; any other plugin gets one entry with its defaults,
# conformance.estimator.<name>. Each entry takes a few seconds (TIMEOUT 60 as a safety net).
# Installed so that out-of-tree estimator authors can run it on their own library.
add_executable(estimator_conformance estimator_conformance.cpp)
target_link_libraries(estimator_conformance PRIVATE ntrailer_conformance_common ntrailer_plugins GTest::gtest Threads::Threads)
# "config-name:arguments" (--h: base sample period of the signal tests; larger where the error
# at 1 ms would sit at the rounding floor and hide the order in h)
set(_est_configs_levant
  "n1_implicit:--param order=1 --param L=1 --param discretisation=implicit"
  "n1_explicit:--param order=1 --param L=1 --param discretisation=explicit_euler"
  "n1_homogeneous:--param order=1 --param L=1 --param discretisation=homogeneous"
  "n2_implicit:--param order=2 --param L=1 --param discretisation=implicit"
  "n2_explicit:--param order=2 --param L=1 --param discretisation=explicit_euler"
  "n2_homogeneous:--param order=2 --param L=1 --param discretisation=homogeneous"
  "n3_implicit:--param order=3 --param L=1 --param discretisation=implicit --h 4e-3"
  "n3_homogeneous:--param order=3 --param L=1 --param discretisation=homogeneous"
  "n4_homogeneous:--param order=4 --param L=1 --param discretisation=homogeneous --h 4e-3"
  "n5_implicit:--param order=5 --param L=1 --param discretisation=implicit --h 0.03"
  "n5_homogeneous:--param order=5 --param L=1 --param discretisation=homogeneous --h 8e-3")
set(_est_configs_filtered
  "exact:--param T_F=0.05 --param discretisation=exact"
  "tustin:--param T_F=0.05 --param discretisation=tustin"
  "backward_euler:--param T_F=0.05 --param discretisation=backward_euler"
  "exact_order2:--param T_F=0.05 --param discretisation=exact --param order=2"
  "tustin_order2:--param T_F=0.05 --param discretisation=tustin --param order=2"
  "backward_euler_order2:--param T_F=0.05 --param discretisation=backward_euler --param order=2")
get_property(_est_conformance_targets GLOBAL PROPERTY NTRAILER_estimator_PLUGINS)
foreach(_est_target IN LISTS _est_conformance_targets)
  string(REGEX REPLACE "^ntrailer_estimator_" "" _est_name "${_est_target}")
  set(_est_entries)
  if(DEFINED _est_configs_${_est_name})
    foreach(_est_cfg IN LISTS _est_configs_${_est_name})
      string(FIND "${_est_cfg}" ":" _est_colon)
      string(SUBSTRING "${_est_cfg}" 0 ${_est_colon} _est_cfg_name)
      math(EXPR _est_colon "${_est_colon} + 1")
      string(SUBSTRING "${_est_cfg}" ${_est_colon} -1 _est_cfg_args)
      separate_arguments(_est_cfg_args UNIX_COMMAND "${_est_cfg_args}")
      add_test(NAME conformance.estimator.${_est_name}.${_est_cfg_name}
               COMMAND estimator_conformance --plugin $<TARGET_FILE:${_est_target}> ${_est_cfg_args})
      list(APPEND _est_entries conformance.estimator.${_est_name}.${_est_cfg_name})
    endforeach()
  else()
    add_test(NAME conformance.estimator.${_est_name}
             COMMAND estimator_conformance --plugin $<TARGET_FILE:${_est_target}>)
    list(APPEND _est_entries conformance.estimator.${_est_name})
  endif()
  set_tests_properties(${_est_entries} PROPERTIES LABELS conformance TIMEOUT 60)
  add_dependencies(estimator_conformance ${_est_target})  # building the suite builds what it tests
endforeach()
install(TARGETS estimator_conformance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# --- end of estimator conformance -------------------------------------------------------------
