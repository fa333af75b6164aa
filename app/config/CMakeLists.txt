# libntrailer_config: what tests, benchmarks, the analysis commands and bindings link to build a run.
add_library(ntrailer_config STATIC config.cpp yaml_view.cpp)
target_include_directories(ntrailer_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_config PUBLIC ntrailer_plugins yaml-cpp)
