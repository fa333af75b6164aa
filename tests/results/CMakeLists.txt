# The results layer: schema, CSV, JSON, the batch database and the reliability of batch commands.
set(fixture_dir ${PROJECT_BINARY_DIR}/test-fixtures)
add_library(ntrailer_tracker_hanging MODULE hanging_tracker.cpp)
target_link_libraries(ntrailer_tracker_hanging PRIVATE ntrailer::sdk)
set_target_properties(ntrailer_tracker_hanging PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${fixture_dir} CXX_VISIBILITY_PRESET hidden)

add_executable(ntrailer_results_tests test_csv.cpp test_summary_schema.cpp test_results_db.cpp
                                      test_resume_key.cpp
                                      test_row_thread.cpp
                                      test_result_cells.cpp
                                      test_first_draws.cpp)
target_link_libraries(ntrailer_results_tests PRIVATE ntrailer_batch GTest::gtest_main)
ntrailer_precompile_headers(ntrailer_results_tests <gtest/gtest.h> <nlohmann/json.hpp>)
ntrailer_no_unity(test_row_thread.cpp)  # unity builds (CMakeLists.txt): temp() as another test file
target_compile_definitions(ntrailer_results_tests PRIVATE NTRAILER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ntrailer_results_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# docs/results.md's field reference is what the schema prints.
add_test(NAME results.schema_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/schema_doc_test.sh
         $<TARGET_FILE:ntrailer_results_schema> ${PROJECT_SOURCE_DIR}/docs/results.md)
set_tests_properties(results.schema_doc PROPERTIES LABELS unit)

# Batch commands under failure: disk full, timeouts, locks, stale resume, bad merges, exit codes.
add_test(NAME results.reliability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reliability_test.sh $<TARGET_FILE:ntrailer>
         ${PROJECT_SOURCE_DIR} ${fixture_dir})
set_tests_properties(results.reliability PROPERTIES LABELS cli TIMEOUT 300 COST 7)  # COST: see tests/cluster/CMakeLists.txt
add_dependencies(ntrailer_results_tests ntrailer_tracker_hanging ntrailer_results_schema)
