# fails when generated/<name> differs from a fresh generation (run the target kanegen_update_generated)
foreach(ext cpp h)
  if(NOT EXISTS "${CHECKED_IN}/${NAME}.${ext}")
    message(FATAL_ERROR "generated/${NAME}/${NAME}.${ext} is missing: run cmake --build <build> --target kanegen_update_generated")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${FRESH}/${NAME}.${ext}" "${CHECKED_IN}/${NAME}.${ext}"
    RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "generated/${NAME}/${NAME}.${ext} differs from a fresh generation of models/${NAME}: "
      "review the change and run cmake --build <build> --target kanegen_update_generated")
  endif()
endforeach()
message(STATUS "generated/${NAME} is up to date")
