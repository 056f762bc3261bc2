# known-answer tests of the biomechanical subroutines (runtime/biomech)
add_executable(kanegen_biomech_test
  torque_test.cpp
  activation_test.cpp
  passive_test.cpp
  contact_test.cpp
  series_elastic_test.cpp
  generators_test.cpp
  data_test.cpp
)
target_link_libraries(kanegen_biomech_test PRIVATE kanegen::biomech GTest::gtest_main)
target_compile_definitions(kanegen_biomech_test PRIVATE
  KANEGEN_DROP_JUMP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../../../models/drop_jump/data")
gtest_discover_tests(kanegen_biomech_test TEST_PREFIX "biomech.")
