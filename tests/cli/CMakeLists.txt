# the kanegen command line
add_executable(kanegen_cli_tests eval_test.cpp)
target_include_directories(kanegen_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(kanegen_cli_tests PRIVATE KANEGEN_EXE="$<TARGET_FILE:kanegen>"
  KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(kanegen_cli_tests kanegen)
gtest_discover_tests(kanegen_cli_tests PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")
