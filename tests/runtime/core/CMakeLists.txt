# the runtime's own pieces (runtime/src): CSV output, the compiled serial vector operations
add_executable(kanegen_runtime_core_tests csv_test.cpp serial_vector_ops_test.cpp)
target_include_directories(kanegen_runtime_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(kanegen_runtime_core_tests PRIVATE kanegen::runtime SUNDIALS::nvecserial GTest::gtest_main)
gtest_discover_tests(kanegen_runtime_core_tests TEST_PREFIX "runtime.")
