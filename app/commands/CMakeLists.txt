# The `ntrailer` executable: one file per command (run/validate/plugins in main.cpp).
add_library(ntrailer_commands STATIC analysis.cpp batch_command.cpp command_line.cpp compare.cpp plugins_command.cpp run_command.cpp
            schema_command.cpp sweep.cpp)
target_include_directories(ntrailer_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_commands PUBLIC ntrailer_batch Boost::program_options)
ntrailer_precompile_headers(ntrailer_commands <boost/program_options.hpp> <boost/dll/shared_library.hpp>)
target_compile_definitions(ntrailer_commands PRIVATE NTRAILER_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_executable(ntrailer main.cpp)
target_link_libraries(ntrailer PRIVATE ntrailer_commands Threads::Threads)
install(TARGETS ntrailer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/ntrailer/tools)
