# libntrailer_results: the output files of one run.
add_library(ntrailer_results STATIC run_output.cpp)
target_include_directories(ntrailer_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_results PUBLIC ntrailer_config)
