# the runtime's own pieces (runtime/src): CSV output
add_executable(kanegen_runtime_core_tests csv_test.cpp)
target_link_libraries(kanegen_runtime_core_tests PRIVATE kanegen::runtime GTest::gtest_main)
gtest_discover_tests(kanegen_runtime_core_tests TEST_PREFIX "runtime.")
