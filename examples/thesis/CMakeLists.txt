# the thesis drop-jump run (issue 4 item 7): run with examples/thesis/run OUTDIR
add_executable(kanegen_thesis_run ${CMAKE_CURRENT_LIST_DIR}/thesis_run.cpp)
target_link_libraries(kanegen_thesis_run PRIVATE kanegen::simulate kanegen::biomech
  kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin)
