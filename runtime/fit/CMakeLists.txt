# kanegen fit: the score of a match between a simulation and a recording (docs/score.md):
# composable definitions read from the project's TOML tree (kanegen::simulate's reader), the
# thesis presets, evaluation into a breakdown and its JSON (nlohmann-json, as the rest of the
# runtime's JSON). Permissive like the runtime; no GiNaC.
kanegen_runtime_library(fit
  src/measures.cpp
  src/evaluate_component.cpp
  src/evaluate_penalty.cpp
  src/evaluate.cpp
  src/read_components.cpp
  src/read_penalties.cpp
  src/read_score.cpp
  src/presets.cpp
  src/score_json.cpp
)
target_link_libraries(kanegen_fit PUBLIC kanegen::simulate nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

# kanegen match: match files, the objective (scenario -> simulation -> comparison -> score), pagmo's
# algorithms on islands in lockstep rounds with checkpoints, and the output folder of a match
find_package(pagmo CONFIG REQUIRED)
kanegen_runtime_library(match
  src/match_file.cpp
  src/objective.cpp
  src/optimiser.cpp
  src/evaluations_ahead.cpp
  src/least_squares_polish.cpp
  src/overlay.cpp
  src/match_output.cpp
  src/synthetic.cpp
  src/subject_scale.cpp
  src/residuals.cpp
)
target_link_libraries(kanegen_match PUBLIC kanegen::fit kanegen::data kanegen::simulate kanegen::signal Pagmo::pagmo
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)

# islands on MPI ranks (OpenMPI), when MPI is there
find_package(MPI COMPONENTS CXX)
set(KANEGEN_WITH_MPI ${MPI_CXX_FOUND} CACHE INTERNAL "kanegen::match is built with MPI")
if(MPI_CXX_FOUND)
  target_sources(kanegen_match PRIVATE src/mpi_runner.cpp)
  target_link_libraries(kanegen_match PUBLIC MPI::MPI_CXX)
  target_compile_definitions(kanegen_match PUBLIC KANEGEN_WITH_MPI=1)
  set(KANEGEN_WITH_MPI ON CACHE INTERNAL "kanegen match --mpi is built")
else()
  set(KANEGEN_WITH_MPI OFF CACHE INTERNAL "kanegen match --mpi is built")
  message(STATUS "kanegen: MPI not found, kanegen match --mpi not built (Debian: libopenmpi-dev, openmpi-bin)")
endif()
