# the Whipple bicycle (examples/bicycle) against the published benchmark of Meijaard et al. (2007)
add_executable(kanegen_bicycle_test bicycle_test.cpp bicycle_simulation_test.cpp)
target_link_libraries(kanegen_bicycle_test PRIVATE kanegen::jit kanegen::simulate GTest::gtest_main)
target_include_directories(kanegen_bicycle_test PRIVATE ${PROJECT_SOURCE_DIR}/examples/bicycle)
target_compile_definitions(kanegen_bicycle_test PRIVATE
  KANEGEN_BICYCLE_MODEL="${PROJECT_SOURCE_DIR}/examples/bicycle/whipple.toml"
  KANEGEN_SHARED_DIR="${KANEGEN_SHARED_DIR}")
gtest_discover_tests(kanegen_bicycle_test TEST_PREFIX "example."
  PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# the example's command writes benchmark.json with every key
add_test(NAME example.bicycle_run
  COMMAND ${CMAKE_COMMAND} -DRUN=${PROJECT_SOURCE_DIR}/examples/bicycle/run
    -DPROGRAM=$<TARGET_FILE:kanegen_bicycle_benchmark> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bicycle_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_check.cmake)
