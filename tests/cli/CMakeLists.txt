# the kanegen command line
add_executable(kanegen_cli_tests eval_test.cpp)
target_include_directories(kanegen_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(kanegen_cli_tests PRIVATE KANEGEN_EXE="$<TARGET_FILE:kanegen>"
  KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(kanegen_cli_tests kanegen)
gtest_discover_tests(kanegen_cli_tests PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# the diagnosis suite's small version (examples/diagnosis): the hidden mechanism named, nothing
# named in the null case, resumed to the same result
add_test(NAME examples_diagnosis
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/diagnosis_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/diagnosis)
set_tests_properties(examples_diagnosis PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache"
  TIMEOUT 900)

# kanegen cache list / clean
add_test(NAME cli.cache_list_and_clean
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cache_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cache)

# a failed simulation names its cause and keeps what it computed
add_test(NAME cli.failed_simulation_keeps_its_samples
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/failure_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/failure)
set_tests_properties(cli.failed_simulation_keeps_its_samples PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# kanegen simulate --input: a time-varying input from a CSV column
add_test(NAME cli.time_varying_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/input_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/input)
set_tests_properties(cli.time_varying_input PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# kanegen run --opensim: the time series as OpenSim motion files, the same numbers
add_test(NAME cli.run_writes_opensim_motions
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_opensim_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/opensim)
set_tests_properties(cli.run_writes_opensim_motions PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# kanegen import-autolev: located errors, --permissive, an import equal to its listing
add_test(NAME cli.import_autolev
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/import_autolev_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/import_autolev)
set_tests_properties(cli.import_autolev PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# kanegen linearize: a closed form, the output written whole, bad operating points named
add_test(NAME cli.linearize
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/linearize_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/linearize)
set_tests_properties(cli.linearize PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# kanegen simulate solves a constrained model's dependent coordinates at the values set
add_test(NAME cli.simulate_solves_dependent_coordinates
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulate_constrained_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/simulate_constrained)
set_tests_properties(cli.simulate_solves_dependent_coordinates PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# the drop-jump library's series elastic component: its overlay is the series-elastic formulation
# a scenario overlay removing included generators: the run of the base with them silenced
add_test(NAME cli.scenario_removes_generators
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/remove_generators_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/remove_generators)
set_tests_properties(cli.scenario_removes_generators PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# the MTP joint mechanism over the rigid-foot base: the pin base again
add_test(NAME cli.mechanism_mtp_joint
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mechanism_mtp_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mechanism_mtp)
set_tests_properties(cli.mechanism_mtp_joint PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

add_test(NAME cli.mechanism_series_elastic
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mechanism_sec_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mechanism_sec)
set_tests_properties(cli.mechanism_series_elastic PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")
