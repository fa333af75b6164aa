# The Python examples, each run by ctest on a short horizon (--quick) into a scratch folder. The
# folders are removed first (fixture python_examples): a sweep's --out folder written by an older
# build (other summary columns) is refused, as it should be, so every ctest run starts afresh.
set(ntrailer_python_examples fig6_left gain_tf_heatmap python_tracker)
set(ntrailer_python_example_dirs)
foreach(name IN LISTS ntrailer_python_examples)
  list(APPEND ntrailer_python_example_dirs ${CMAKE_CURRENT_BINARY_DIR}/${name})
endforeach()
add_test(NAME python_examples_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${ntrailer_python_example_dirs})
set_tests_properties(python_examples_clean PROPERTIES LABELS python FIXTURES_SETUP python_examples)
foreach(name IN LISTS ntrailer_python_examples)
  add_test(NAME python_example_${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py --quick --out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(python_example_${name} PROPERTIES LABELS python TIMEOUT 300 FIXTURES_REQUIRED python_examples
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NTRAILER_CLI=$<TARGET_FILE:ntrailer>;MPLBACKEND=Agg")
endforeach()
