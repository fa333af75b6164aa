# The Python module's tests (pytest with /usr/bin/python3's Debian packages), one ctest entry per
# file so that ctest -j runs them side by side. Label: python.
file(GLOB ntrailer_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test IN LISTS ntrailer_python_tests)
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NTRAILER_CLI=$<TARGET_FILE:ntrailer>;MPLBACKEND=Agg;NTRAILER_BUILD_DIR=${PROJECT_BINARY_DIR}")
endforeach()
