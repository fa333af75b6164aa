# libntrailer_batch: many runs in forked worker processes (crash isolation, timeouts, resume) and
# their results database (SQLite); the sweep file and its plan.
find_package(SQLite3 REQUIRED)
add_library(ntrailer_batch STATIC aggregate.cpp batch.cpp grid_values.cpp point_stats.cpp progress.cpp results_db.cpp
            resume_key.cpp sweep_spec.cpp worker.cpp
            lane_groups.cpp
            timeline.cpp
            result_cells.cpp)
ntrailer_no_unity(results_db.cpp)  # unity builds (CMakeLists.txt): now_s() as another file
target_include_directories(ntrailer_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ntrailer_batch PUBLIC ntrailer_results SQLite::SQLite3)
ntrailer_precompile_headers(ntrailer_batch <nlohmann/json.hpp> <boost/dll/shared_library.hpp>)
