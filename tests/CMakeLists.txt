include(GoogleTest)
set(KANEGEN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "reference material (thesis, recordings); tests skip without it")

add_subdirectory(generator)
add_subdirectory(runtime)
add_subdirectory(models)
add_subdirectory(cli)
add_subdirectory(examples)

# examples against their stored output
add_test(NAME example.double_pendulum
  COMMAND ${PROJECT_SOURCE_DIR}/examples/double_pendulum/run $<TARGET_FILE:kanegen> ${CMAKE_BINARY_DIR}/examples-out)
set_tests_properties(example.double_pendulum PROPERTIES ENVIRONMENT "KANEGEN_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache")

# the command line: a bad model gives one file:line:col message, exit 1, and no output files
add_test(NAME cli.bad_model_reports_location
  COMMAND ${CMAKE_COMMAND} -DKANEGEN=$<TARGET_FILE:kanegen> -DWORK=${CMAKE_BINARY_DIR}/cli-test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_model.cmake)

# kanegen as an installed, relocatable CMake package used by a separate project
add_test(NAME install.package_used_by_another_project
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/install-test)
set_tests_properties(install.package_used_by_another_project PROPERTIES TIMEOUT 600)

# kanegen added to another project with add_subdirectory (configured: flags, targets)
add_test(NAME install.added_with_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/install/subdirectory -B ${CMAKE_BINARY_DIR}/subdirectory-test
    -DKANEGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR})
set_tests_properties(install.added_with_add_subdirectory PROPERTIES
  PASS_REGULAR_EXPRESSION "parent flags kept, no repository models, the user's model defined")
