# libntrailer_config: what tests, benchmarks, the analysis commands and bindings link to build a run.
add_library(ntrailer_config STATIC config.cpp plugin_block.cpp schema.cpp schema_format.cpp yaml_view.cpp)
target_include_directories(ntrailer_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_config PUBLIC ntrailer_plugins yaml-cpp ntrailer_controller_sdk)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(ntrailer_config PRIVATE nlohmann_json::nlohmann_json)
ntrailer_precompile_headers(ntrailer_config <yaml-cpp/yaml.h> <boost/dll/shared_library.hpp>)
