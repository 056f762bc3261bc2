# generator tests: errors, reuse, code emission
add_executable(kanegen_generator_tests model_errors_test.cpp overlay_test.cpp loads_test.cpp codegen_test.cpp)
target_link_libraries(kanegen_generator_tests PRIVATE kanegen::jit GTest::gtest_main)
target_compile_definitions(kanegen_generator_tests PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(kanegen_generator_tests PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# the checked-in copies in generated/ are what the build generates from models/
foreach(m ${KANEGEN_MODELS})
  add_test(NAME generated_copy_up_to_date.${m}
    COMMAND ${CMAKE_COMMAND}
      -DFRESH=${CMAKE_BINARY_DIR}/models/kanegen_models/${m}
      -DCHECKED_IN=${PROJECT_SOURCE_DIR}/generated/${m} -DNAME=${m}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_generated.cmake)
endforeach()
