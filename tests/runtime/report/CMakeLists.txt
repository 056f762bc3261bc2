# tests of runtime/report: the CSV reader's errors, the channels' groups and units, each kind of
# folder's sections against the files they were made from, the page (inlined, escaped, atomic);
# and the page of a small simulation in headless Chromium
add_executable(kanegen_report_test
  csv_columns_test.cpp
  channels_test.cpp
  stick_figure_test.cpp
  recorded_figure_test.cpp
  simulation_sections_test.cpp
  match_sections_test.cpp
  diagnosis_sections_test.cpp
  spectral_sections_test.cpp
  page_test.cpp
)
target_link_libraries(kanegen_report_test PRIVATE kanegen::report GTest::gtest_main)
gtest_discover_tests(kanegen_report_test TEST_PREFIX "report.")

add_test(NAME report.browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:kanegen> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(report.browser PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache"
  SKIP_RETURN_CODE 77 TIMEOUT 300)
