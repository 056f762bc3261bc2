# the thesis drop jump itself is scenario files run by kanegen run (examples/thesis/run OUTDIR)

# the touchdown-posture scan (docs/simulation.md)
add_executable(kanegen_posture_scan ${CMAKE_CURRENT_LIST_DIR}/posture_scan.cpp)
target_link_libraries(kanegen_posture_scan PRIVATE kanegen::simulate kanegen::model_drop_jump_compliant)

# maximum jump height over the activations (pagmo CMA-ES; docs/simulation.md)
find_package(pagmo CONFIG QUIET)
if(pagmo_FOUND)
  add_executable(kanegen_optimise_jump ${CMAKE_CURRENT_LIST_DIR}/optimise_jump.cpp)
  target_link_libraries(kanegen_optimise_jump PRIVATE kanegen::simulate Pagmo::pagmo
    kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin)
else()
  message(STATUS "kanegen: pagmo not found, examples/thesis/optimise_jump not built (Debian: libpagmo-dev)")
endif()
