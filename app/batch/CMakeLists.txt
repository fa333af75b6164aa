# libntrailer_batch: many runs in forked worker processes (crash isolation, resume).
add_library(ntrailer_batch STATIC batch.cpp)
target_include_directories(ntrailer_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_batch PUBLIC ntrailer_results)
