# model tests: textbook closed forms, a second formulation (RNEA), conservation by integration, the
# generated derivatives against central differences, constrained systems
add_executable(kanegen_model_tests textbook_test.cpp chain_test.cpp conservation_test.cpp drop_jump_test.cpp
  derivatives_test.cpp constrained_test.cpp)
target_include_directories(kanegen_model_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(kanegen_model_tests PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(kanegen_model_tests PRIVATE kanegen::jit GTest::gtest_main
  kanegen::model_pendulum kanegen::model_double_pendulum kanegen::model_mass_spring_damper
  kanegen::model_rigid_body_3d kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin
  kanegen::model_drop_jump_pin_knee kanegen::model_hopper)
gtest_discover_tests(kanegen_model_tests PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")
