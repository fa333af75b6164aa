# The `ntrailer` executable: one file per command (run/validate/plugins in main.cpp).
add_library(ntrailer_commands STATIC analysis.cpp batch_command.cpp command_line.cpp compare.cpp plugins_command.cpp run_command.cpp
            schema_command.cpp sweep.cpp)
target_include_directories(ntrailer_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_commands PUBLIC ntrailer_batch Boost::program_options)
ntrailer_precompile_headers(ntrailer_commands <boost/program_options.hpp> <boost/dll/shared_library.hpp>)
target_compile_definitions(ntrailer_commands PRIVATE NTRAILER_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

add_executable(ntrailer main.cpp)
target_link_libraries(ntrailer PRIVATE ntrailer_commands Threads::Threads)
# Start-up (docs/performance.md, "End to end"): yaml-cpp, SQLite and Boost.Program_options linked into
# the executable from their archives where they exist, after the libraries that use them, so that
# --as-needed drops their shared libraries: three fewer to map and bind at every start (≈ 1.2 ms of
# CPU of a 10-ms run). The Python module and the tests keep the shared ones.
# tests/cli/startup_libraries_test.sh checks which libraries a plain run loads.
find_library(NTRAILER_YAML_CPP_ARCHIVE libyaml-cpp.a)
find_library(NTRAILER_SQLITE_ARCHIVE libsqlite3.a)
find_library(NTRAILER_PROGRAM_OPTIONS_ARCHIVE libboost_program_options.a)
set(NTRAILER_STATIC_THIRD_PARTY OFF CACHE INTERNAL "")
if(NTRAILER_YAML_CPP_ARCHIVE AND NTRAILER_SQLITE_ARCHIVE AND NTRAILER_PROGRAM_OPTIONS_ARCHIVE)
  target_link_libraries(ntrailer PRIVATE ntrailer_batch ntrailer_results ntrailer_config ${NTRAILER_YAML_CPP_ARCHIVE}
                                         ${NTRAILER_SQLITE_ARCHIVE} ${NTRAILER_PROGRAM_OPTIONS_ARCHIVE} ${CMAKE_DL_LIBS} m)
  set(NTRAILER_STATIC_THIRD_PARTY ON CACHE INTERNAL "")
endif()
install(TARGETS ntrailer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/ntrailer/tools)
