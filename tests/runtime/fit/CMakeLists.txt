# tests of runtime/fit: each component kind and group against hand-computed numbers, the penalties
# at and beyond their thresholds, the thesis presets on synthetic comparisons with known differences
# and against the thesis' published component tables, the JSON breakdown, and the file:line:col
# errors of bad definitions
add_executable(kanegen_fit_test
  components_test.cpp
  penalties_test.cpp
  presets_test.cpp
  score_file_test.cpp
  score_json_test.cpp
)
target_link_libraries(kanegen_fit_test PRIVATE kanegen::fit GTest::gtest_main)
target_compile_definitions(kanegen_fit_test PRIVATE KANEGEN_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
gtest_discover_tests(kanegen_fit_test TEST_PREFIX "fit.")

# the match library: the optimiser on closed-form problems (determinism, checkpoint and resume, the
# threads), the least-squares polish on a curve fit with a known truth
add_executable(kanegen_match_test optimiser_test.cpp least_squares_polish_test.cpp match_file_test.cpp residuals_test.cpp)
target_link_libraries(kanegen_match_test PRIVATE kanegen::match GTest::gtest_main)
target_compile_definitions(kanegen_match_test PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(kanegen_match_test TEST_PREFIX "match.")

# the hopper twin experiment as a user runs it: score below 1 %, the hidden numbers recovered, and a
# run killed with SIGKILL and resumed ending exactly as the uninterrupted one
add_test(NAME examples_match_hopper_twin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hopper_twin_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/hopper_twin)
set_tests_properties(examples_match_hopper_twin PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# kanegen match on 2 and 3 MPI ranks (loopback) against the threads' result, with a worker failing,
# dying and stalling; the probe tells whether this machine's OpenMPI survives a dead process
find_program(KANEGEN_MPIRUN mpirun)
if(KANEGEN_MPIRUN AND KANEGEN_WITH_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
  add_executable(kanegen_mpi_recovery_probe mpi_recovery_probe.cpp)
  target_link_libraries(kanegen_mpi_recovery_probe PRIVATE MPI::MPI_CXX)
  add_test(NAME examples_match_mpi
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/mpi $<TARGET_FILE:kanegen_mpi_recovery_probe>)
  set_tests_properties(examples_match_mpi PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache"
    TIMEOUT 400 SKIP_RETURN_CODE 77)
endif()

# the thesis twin experiment, short version (six hidden numbers of the compliant drop jump)
add_test(NAME examples_match_thesis_twin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/thesis_twin_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/thesis_twin)
set_tests_properties(examples_match_thesis_twin PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache"
  TIMEOUT 600)

# subject scaling: the rules on synthetic standing postures, the overlay read back, and OpenCap
# subjects 4 and 11 scaled (skipped without ../shared)
add_executable(kanegen_scale_test subject_scale_test.cpp)
target_link_libraries(kanegen_scale_test PRIVATE kanegen::match GTest::gtest_main)
target_compile_definitions(kanegen_scale_test PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KANEGEN_SHARED_DIR="${KANEGEN_SHARED_DIR}")
gtest_discover_tests(kanegen_scale_test TEST_PREFIX "fit.")
