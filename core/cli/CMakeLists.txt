# The application layer: strict YAML config, result files, and the `ntrailer` executable.
add_library(ntrailer_app STATIC analysis.cpp batch.cpp command_line.cpp compare.cpp config.cpp run_output.cpp sweep.cpp
  yaml_view.cpp)
target_include_directories(ntrailer_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_app PUBLIC ntrailer_plugins yaml-cpp Boost::program_options)
target_compile_definitions(ntrailer_app PRIVATE NTRAILER_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_executable(ntrailer main.cpp)
target_link_libraries(ntrailer PRIVATE ntrailer_app Boost::program_options Threads::Threads)
install(TARGETS ntrailer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/ntrailer/tools)
