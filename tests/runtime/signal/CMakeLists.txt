# known-answer tests of the signal toolkit (runtime/signal)
add_executable(kanegen_signal_test
  spectrum_test.cpp
  butterworth_test.cpp
  cutoff_selection_test.cpp
  events_test.cpp
  csv_table_test.cpp
  linear_series_test.cpp
)
target_link_libraries(kanegen_signal_test PRIVATE kanegen::signal GTest::gtest_main GTest::gmock)
gtest_discover_tests(kanegen_signal_test TEST_PREFIX "signal.")

# the Alcantara 2022 real-data example, rerun and compared with its committed output; skipped
# when the reference material (KANEGEN_SHARED_DIR, see tests/CMakeLists.txt) is absent
if(NOT DEFINED KANEGEN_SHARED_DIR)
  set(KANEGEN_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../../shared")
endif()
set(KANEGEN_SPECTRAL_EXAMPLES "${CMAKE_CURRENT_SOURCE_DIR}/../../../examples/spectral")
if(NOT TARGET kanegen_alcantara_spectral)
  add_subdirectory(${KANEGEN_SPECTRAL_EXAMPLES} ${CMAKE_CURRENT_BINARY_DIR}/examples_spectral)
endif()
add_executable(kanegen_alcantara_example_test alcantara_example_test.cpp)
target_link_libraries(kanegen_alcantara_example_test PRIVATE GTest::gtest_main)
add_dependencies(kanegen_alcantara_example_test kanegen_alcantara_spectral)
target_compile_definitions(kanegen_alcantara_example_test PRIVATE
  KANEGEN_SHARED_DIR_DEFAULT="${KANEGEN_SHARED_DIR}"
  KANEGEN_ALCANTARA_RUN="${KANEGEN_SPECTRAL_EXAMPLES}/alcantara/run"
  KANEGEN_ALCANTARA_EXPECTED="${KANEGEN_SPECTRAL_EXAMPLES}/alcantara/expected"
  KANEGEN_ALCANTARA_PROGRAM="$<TARGET_FILE:kanegen_alcantara_spectral>"
  KANEGEN_ALCANTARA_OUT="${CMAKE_CURRENT_BINARY_DIR}/alcantara_out")
gtest_discover_tests(kanegen_alcantara_example_test TEST_PREFIX "signal.")
