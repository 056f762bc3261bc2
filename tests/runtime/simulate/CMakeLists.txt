# kanegen simulate: scenario files, their resolution and simulation, the thesis drop jump as
# scenarios (against the reference driver of tests/reference/legacy_drop_jump), and the thesis examples
add_library(kanegen_legacy_drop_jump STATIC
  ${PROJECT_SOURCE_DIR}/tests/reference/legacy_drop_jump/legacy_drop_jump.cpp
  ${PROJECT_SOURCE_DIR}/tests/reference/legacy_drop_jump/legacy_touchdown.cpp)
target_include_directories(kanegen_legacy_drop_jump PUBLIC ${PROJECT_SOURCE_DIR}/tests/reference/legacy_drop_jump)
target_link_libraries(kanegen_legacy_drop_jump PUBLIC kanegen::simulate PRIVATE fmt::fmt)

add_executable(kanegen_simulate_test
  scenario_file_test.cpp
  resolve_test.cpp
  takeoff_test.cpp
  generators_test.cpp
  simulation_test.cpp
  regression_test.cpp
  hopper_test.cpp
  jacobian_test.cpp
)
target_include_directories(kanegen_simulate_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_simulate_test PRIVATE kanegen::simulate kanegen_legacy_drop_jump GTest::gtest_main
  kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin kanegen::model_hopper)
target_compile_definitions(kanegen_simulate_test PRIVATE
  KANEGEN_THESIS_EXAMPLES="${PROJECT_SOURCE_DIR}/examples/thesis"
  KANEGEN_HOPPER_EXAMPLES="${PROJECT_SOURCE_DIR}/examples/hopper")
gtest_discover_tests(kanegen_simulate_test TEST_PREFIX "simulate.")

# the thesis examples' programs (posture scan, jump-height optimiser), built here until examples/ has
# its own CMakeLists
if(NOT TARGET kanegen_posture_scan)
  add_subdirectory(${PROJECT_SOURCE_DIR}/examples/thesis ${CMAKE_CURRENT_BINARY_DIR}/examples_thesis)
endif()

# examples/thesis/run as a user runs it (kanegen run on the scenarios), and the jump-height optimiser
# (pagmo) with its checkpoint
add_test(NAME examples_thesis_run
  COMMAND ${CMAKE_COMMAND} -DRUN=${PROJECT_SOURCE_DIR}/examples/thesis/run
    -DEXE=$<TARGET_FILE:kanegen> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/thesis_run_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/thesis_run.cmake)
set_tests_properties(examples_thesis_run PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")
if(TARGET kanegen_optimise_jump)
  add_test(NAME examples_optimise_jump
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:kanegen_optimise_jump>
      -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/thesis/drop_jump_pin.toml
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/optimise_jump_out
      -P ${CMAKE_CURRENT_SOURCE_DIR}/optimise_jump.cmake)
endif()

# the hopper scenario from files alone, as a user runs it: kanegen run examples/hopper/landing.toml
add_test(NAME examples_hopper_run
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:kanegen> -DSCENARIO=${PROJECT_SOURCE_DIR}/examples/hopper/landing.toml
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hopper_run_out -P ${CMAKE_CURRENT_SOURCE_DIR}/hopper_run.cmake)
set_tests_properties(examples_hopper_run PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")
