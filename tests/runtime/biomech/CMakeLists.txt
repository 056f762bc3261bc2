# known-answer tests of the biomechanical subroutines (runtime/biomech), and their derivatives
add_executable(kanegen_biomech_test
  torque_test.cpp
  activation_test.cpp
  passive_test.cpp
  contact_test.cpp
  series_elastic_test.cpp
  derivatives_test.cpp
)
target_include_directories(kanegen_biomech_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_biomech_test PRIVATE kanegen::biomech Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(kanegen_biomech_test TEST_PREFIX "biomech.")
