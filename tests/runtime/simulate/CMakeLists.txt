# the drop-jump simulation driver (runtime/simulate) and the thesis run example (examples/thesis)
add_executable(kanegen_simulate_test drop_jump_test.cpp)
target_link_libraries(kanegen_simulate_test PRIVATE kanegen::simulate GTest::gtest_main
  kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin)
target_compile_definitions(kanegen_simulate_test PRIVATE
  KANEGEN_DROP_JUMP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../../../models/drop_jump/data"
  KANEGEN_THESIS_EXAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/thesis")
gtest_discover_tests(kanegen_simulate_test TEST_PREFIX "simulate.")

# the thesis run program, built here until examples/ has its own CMakeLists (examples/thesis/run finds it)
if(NOT TARGET kanegen_thesis_run)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/thesis ${CMAKE_CURRENT_BINARY_DIR}/examples_thesis)
endif()

# examples/thesis/run as a user runs it, and the jump-height optimiser (pagmo) with its checkpoint
add_test(NAME examples_thesis_run
  COMMAND ${CMAKE_COMMAND} -DRUN=${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/thesis/run
    -DEXE=$<TARGET_FILE:kanegen_thesis_run> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/thesis_run_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/thesis_run.cmake)
if(TARGET kanegen_optimise_jump)
  add_test(NAME examples_optimise_jump
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:kanegen_optimise_jump>
      -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/../../../models/drop_jump/data
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/optimise_jump_out
      -P ${CMAKE_CURRENT_SOURCE_DIR}/optimise_jump.cmake)
endif()
