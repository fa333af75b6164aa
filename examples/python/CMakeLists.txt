# The Python examples, each run by ctest on a short horizon (--quick) into a scratch folder.
foreach(name fig6_left gain_tf_heatmap python_tracker)
  add_test(NAME python_example_${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py --quick --out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(python_example_${name} PROPERTIES LABELS python TIMEOUT 300
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NTRAILER_CLI=$<TARGET_FILE:ntrailer>;MPLBACKEND=Agg")
endforeach()
