# tests of runtime/data: the readers (small files the tests write, fuzzed copies of them), the
# recording format, the processing steps on synthetic data with known answers, and the real
# recordings in KANEGEN_SHARED_DIR/data/real (skipped when absent)
add_executable(kanegen_data_test
  channel_table_test.cpp
  trc_test.cpp
  storage_test.cpp
  c3d_test.cpp
  real_data_test.cpp
  recording_io_test.cpp
  processing_steps_test.cpp
  processing_plan_test.cpp
  real_processing_test.cpp
)
target_link_libraries(kanegen_data_test PRIVATE kanegen::data GTest::gtest_main)
target_compile_definitions(kanegen_data_test PRIVATE
  KANEGEN_SHARED_DIR="${KANEGEN_SHARED_DIR}"
  KANEGEN_OPENCAP_PLAN="${PROJECT_SOURCE_DIR}/examples/recordings/opencap/processing.toml"
  KANEGEN_DATA_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
gtest_discover_tests(kanegen_data_test TEST_PREFIX "data.")

# the OpenCap recordings example through the kanegen CLI (skips without the reference material)
add_test(NAME examples_recordings_opencap
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples_recordings_opencap_test.sh $<TARGET_FILE:kanegen>
    ${CMAKE_BINARY_DIR}/examples-out/recordings_opencap)
set_tests_properties(examples_recordings_opencap PROPERTIES
  ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache;KANEGEN_SHARED_DIR=${KANEGEN_SHARED_DIR}")
