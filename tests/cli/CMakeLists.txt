add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR}
         ${PROJECT_BINARY_DIR}/test-fixtures)
set_tests_properties(cli PROPERTIES LABELS cli)
# The installed SDK, an out-of-tree plugin built against it, and the conformance suite run on it.
add_test(NAME sdk.out_of_tree COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(sdk.out_of_tree PROPERTIES LABELS "sdk;conformance" TIMEOUT 300 COST 14)  # COST: see tests/cluster/CMakeLists.txt
add_test(NAME sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR}
         ${PROJECT_BINARY_DIR}/test-fixtures)
set_tests_properties(sweep PROPERTIES LABELS cli TIMEOUT 300)
# Sweep files: zipped axes, gridded plugin blocks as numeric columns, per-grid-point statistics.
add_test(NAME sweep.spec COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_spec_test.sh $<TARGET_FILE:ntrailer>
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-fixtures)
set_tests_properties(sweep.spec PROPERTIES LABELS cli TIMEOUT 300)
# The figure tool (tools/plot.py) on a short run: every subcommand writes its PNG and SVG.
add_test(NAME plot COMMAND bash ${PROJECT_SOURCE_DIR}/tools/test_plot.sh $<TARGET_FILE:ntrailer>)
set_tests_properties(plot PROPERTIES LABELS cli TIMEOUT 300 COST 9 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})  # COST: see tests/cluster/CMakeLists.txt
# The controller's signals as appended time-series columns.
add_test(NAME cli.signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signals_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.signals PROPERTIES LABELS cli)
# Bad plugin files and folders, plugin names and sizes, design's tracker capability (issue 10).
add_test(NAME cli.plugin_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_files_test.sh $<TARGET_FILE:ntrailer>
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-fixtures)
set_tests_properties(cli.plugin_files PROPERTIES LABELS cli TIMEOUT 120)
# The key reference of docs/configuration.md is generated from the config schema (app/config/schema.cpp).
add_test(NAME docs.schema COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schema_doc_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.schema PROPERTIES LABELS "cli;docs")
# plant.actuator: bounds never exceeded, far bounds bit-identical to none, bad bounds refused (issue 11).
add_test(NAME cli.actuator COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/actuator_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.actuator PROPERTIES LABELS cli TIMEOUT 120)
# Reference plugins: unicycle keys = plugin bits, a waypoint path tracked, bad paths at their key.
add_test(NAME cli.reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.reference PROPERTIES LABELS cli TIMEOUT 120)

# The scenario suite (docs/scenarios.md): every scenario to its stated termination, with its check
# (swept ring of the EU turning circle, off-tracking of the 90° turn, ...). Needs Debian's numpy and
# matplotlib (tools/scenario_swept.py), hence /usr/bin/python3.
find_program(NTRAILER_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NTRAILER_SYSTEM_PYTHON3)
  add_test(NAME scenarios COMMAND ${NTRAILER_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/scenarios_test.py
           $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenarios PROPERTIES LABELS scenarios TIMEOUT 180)
endif()
# sweep --lanes: runs in SIMD lanes equal the scalar rows, fall back with a notice (issue 14 goal 4).
add_test(NAME cli.lanes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lanes_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR}
         ${PROJECT_BINARY_DIR}/test-fixtures)
set_tests_properties(cli.lanes PROPERTIES LABELS cli TIMEOUT 300)
# The shared libraries a plain run loads: no SQLite or Ipopt (start-up, issue 14).
add_test(NAME cli.startup_libraries COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries_test.sh
         $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR} ${NTRAILER_STATIC_THIRD_PARTY})
set_tests_properties(cli.startup_libraries PROPERTIES LABELS cli)
# The run-notice channel: the off-axle reference's cusp note in summary.json, on stderr once, in a sweep's rows (issue 12).
add_test(NAME cli.notices COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/notices_test.sh $<TARGET_FILE:ntrailer> ${PROJECT_SOURCE_DIR}
         ${PROJECT_BINARY_DIR}/test-fixtures)
set_tests_properties(cli.notices PROPERTIES LABELS cli TIMEOUT 120)
