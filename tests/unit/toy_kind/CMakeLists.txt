# A toy third plugin kind in the test tree only (not installed): its header (greeter.hpp), one
# plugin (hello.cpp -> libntrailer_greeter_hello.so), a unit test loading it through the registry,
# and the kind-independent conformance checks run on it.
set(toy_dir ${PROJECT_BINARY_DIR}/test-fixtures/toy_kind)
add_library(ntrailer_greeter_hello MODULE hello.cpp)
target_link_libraries(ntrailer_greeter_hello PRIVATE ntrailer::sdk)
set_target_properties(ntrailer_greeter_hello PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${toy_dir}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_executable(toy_kind_tests test_toy_kind.cpp)
target_link_libraries(toy_kind_tests PRIVATE ntrailer_plugins GTest::gtest_main)
target_compile_definitions(toy_kind_tests PRIVATE NTRAILER_TOY_PLUGIN_DIR="${toy_dir}")
add_dependencies(toy_kind_tests ntrailer_greeter_hello ntrailer_tracker_vfo ntrailer_estimator_levant)
gtest_discover_tests(toy_kind_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

add_executable(toy_conformance toy_conformance.cpp)
target_link_libraries(toy_conformance PRIVATE ntrailer_conformance_common ntrailer_plugins GTest::gtest)
add_dependencies(toy_conformance ntrailer_greeter_hello)
add_test(NAME conformance.greeter.hello COMMAND toy_conformance --plugin $<TARGET_FILE:ntrailer_greeter_hello>)
set_tests_properties(conformance.greeter.hello PROPERTIES LABELS "conformance;unit" TIMEOUT 60)
