find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(results)
add_subdirectory(conformance)
add_subdirectory(cluster)
if(NTRAILER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# Bit-identical results across refactors: every run config, variants through other code paths, a
# small sweep and the analysis commands, compared as IEEE-754 bits with tests/golden/golden.json.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME golden COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py check
         $<TARGET_FILE:ntrailer> ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.json)
set_tests_properties(golden PROPERTIES LABELS cli TIMEOUT 300 COST 14)  # COST: see tests/cluster/CMakeLists.txt
# The numbers the README and docs quote, rerun (tools/refresh_docs.sh redraws the figures).
add_test(NAME docs.numbers COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_numbers.py
         $<TARGET_FILE:ntrailer>)
set_tests_properties(docs.numbers PROPERTIES LABELS docs TIMEOUT 300)
