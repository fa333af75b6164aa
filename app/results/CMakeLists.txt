# libntrailer_results: the results schema and the output files of one run (CSV, JSON).
find_package(nlohmann_json 3 REQUIRED)
add_library(ntrailer_results STATIC
  atomic_file.cpp
  block_queue.cpp
  csv.cpp
  row_layout.cpp
  row_thread.cpp
  run_output.cpp
  summary_schema.cpp)
target_include_directories(ntrailer_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(ntrailer_results PUBLIC ntrailer_config nlohmann_json::nlohmann_json Threads::Threads)

# Prints the field reference of the results schema (docs/results.md holds it; a test compares).
add_executable(ntrailer_results_schema print_schema.cpp)
target_link_libraries(ntrailer_results_schema PRIVATE ntrailer_results)
