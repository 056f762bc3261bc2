# the drop-jump simulation driver (runtime/simulate) and the thesis run example (examples/thesis)
add_executable(kanegen_simulate_test drop_jump_test.cpp)
target_link_libraries(kanegen_simulate_test PRIVATE kanegen::simulate GTest::gtest_main
  kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin)
target_compile_definitions(kanegen_simulate_test PRIVATE
  KANEGEN_DROP_JUMP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../../../models/drop_jump/data")
gtest_discover_tests(kanegen_simulate_test TEST_PREFIX "simulate.")

# the thesis run program, built here until examples/ has its own CMakeLists (examples/thesis/run finds it)
if(NOT TARGET kanegen_thesis_run)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/thesis ${CMAKE_CURRENT_BINARY_DIR}/examples_thesis)
endif()
