# generator tests: errors, reuse, code emission
add_executable(kanegen_generator_tests model_errors_test.cpp overlay_test.cpp loads_test.cpp outputs_test.cpp
  expression_syntax_test.cpp codegen_test.cpp constraints_test.cpp linearize_test.cpp chain_rule_test.cpp dual_test.cpp
  autolev/lexer_test.cpp autolev/parser_test.cpp autolev/algebra_test.cpp autolev/listing_test.cpp autolev/evaluate_test.cpp
  autolev/semantics_test.cpp autolev/declarations_test.cpp autolev/commands_test.cpp autolev/assignments_test.cpp
  autolev/resolve_test.cpp autolev/writer_test.cpp autolev/import_test.cpp autolev/listings_test.cpp
  autolev/fuzz_test.cpp)
target_link_libraries(kanegen_generator_tests PRIVATE kanegen::jit GTest::gtest_main nlohmann_json::nlohmann_json)
# the importer's parts (generator/src/autolev/*.h) are tested one by one
target_include_directories(kanegen_generator_tests PRIVATE ${PROJECT_SOURCE_DIR}/generator/src ${CMAKE_CURRENT_SOURCE_DIR})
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

# kanegen compare runs on an Autolev listing (a listing against itself: every block the same)
set(KANEGEN_PYDY_DP /usr/lib/python3/dist-packages/sympy/parsing/autolev/test-examples/pydy-example-repo/double_pendulum.al)
if(EXISTS ${KANEGEN_PYDY_DP})
  add_test(NAME cli_compare_autolev_listing
    COMMAND kanegen compare ${KANEGEN_PYDY_DP} ${KANEGEN_PYDY_DP} -n 3)
  set_tests_properties(cli_compare_autolev_listing PROPERTIES
    ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache"
    PASS_REGULAR_EXPRESSION "mass_matrix +0\\.000e\\+00  same.*forcing +0\\.000e\\+00  same")
endif()

# the native compliant model against the thesis listing (needs ../shared; skipped without it)
add_test(NAME cli_compare_native_with_td_v2
  COMMAND ${CMAKE_COMMAND} -DKANEGEN=$<TARGET_FILE:kanegen>
    -DMODEL=${PROJECT_SOURCE_DIR}/models/drop_jump/compliant.toml
    -DLISTING=${PROJECT_SOURCE_DIR}/../shared/thesis/TD_v2.al
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compare_td_v2.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_td_v2.cmake)
set_tests_properties(cli_compare_native_with_td_v2 PROPERTIES
  ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache" SKIP_REGULAR_EXPRESSION "SKIPPED: ")
