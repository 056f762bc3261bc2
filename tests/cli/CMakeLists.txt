# the kanegen command line
add_executable(kanegen_cli_tests eval_test.cpp)
target_include_directories(kanegen_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(kanegen_cli_tests PRIVATE KANEGEN_EXE="$<TARGET_FILE:kanegen>"
  KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(kanegen_cli_tests kanegen)
gtest_discover_tests(kanegen_cli_tests PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# a command-line test: SCRIPT KANEGEN SOURCE_DIR WORK_DIR, with the build's model cache (further
# arguments are test properties)
function(kanegen_cli_test name script work)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${work})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache" ${ARGN})
endfunction()

# the diagnosis suite's small version (examples/diagnosis): the hidden mechanism named, nothing
# named in the null case, resumed to the same result
kanegen_cli_test(examples_diagnosis diagnosis_test.sh diagnosis TIMEOUT 900)
# kanegen cache list / clean (the script uses a cache of its own)
kanegen_cli_test(cli.cache_list_and_clean cache_test.sh cache)
# a failed simulation names its cause and keeps what it computed
kanegen_cli_test(cli.failed_simulation_keeps_its_samples failure_test.sh failure)
# kanegen simulate --input: a time-varying input from a CSV column
kanegen_cli_test(cli.time_varying_input input_test.sh input)
# kanegen run --opensim: the time series as OpenSim motion files, the same numbers
kanegen_cli_test(cli.run_writes_opensim_motions run_opensim_test.sh opensim)
# kanegen import-autolev: located errors, --permissive, an import equal to its listing
kanegen_cli_test(cli.import_autolev import_autolev_test.sh import_autolev)
# kanegen linearize: a closed form, the output written whole, bad operating points named
kanegen_cli_test(cli.linearize linearize_test.sh linearize)
# kanegen simulate solves a constrained model's dependent coordinates at the values set
kanegen_cli_test(cli.simulate_solves_dependent_coordinates simulate_constrained_test.sh simulate_constrained)
# the drop-jump library's series elastic component: its overlay is the series-elastic formulation
kanegen_cli_test(cli.mechanism_series_elastic mechanism_sec_test.sh mechanism_sec)
# a scenario overlay removing included generators: the run of the base with them silenced
kanegen_cli_test(cli.scenario_removes_generators remove_generators_test.sh remove_generators)
# the MTP joint mechanism over the rigid-foot base: the pin base again
kanegen_cli_test(cli.mechanism_mtp_joint mechanism_mtp_test.sh mechanism_mtp)
