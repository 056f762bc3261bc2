# kanegen generator: GPL-2.0-or-later (it links GiNaC); see generator/LICENSE
add_library(kanegen_generator
  src/spec.cpp
  src/system.cpp
  src/expression_syntax.cpp
  src/kane.cpp
  src/derivatives.cpp
  src/derivative_functions.cpp
  src/chain_rule.cpp
  src/dual.cpp
  src/constraints.cpp
  src/linearize.cpp
  src/codegen.cpp
  src/pipeline.cpp
  src/autolev/lexer.cpp
  src/autolev/parser.cpp
  src/autolev/algebra.cpp
  src/autolev/listing.cpp
  src/autolev/evaluate.cpp
  src/autolev/semantics.cpp
  src/autolev/declarations.cpp
  src/autolev/commands.cpp
  src/autolev/assignments.cpp
  src/autolev/resolve.cpp
  src/autolev/writer.cpp
  src/autolev/constraints.cpp
  src/autolev/import.cpp
)
add_library(kanegen::generator ALIAS kanegen_generator)
target_include_directories(kanegen_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# the runtime (permissive) for its atomic file writes
target_link_libraries(kanegen_generator PUBLIC PkgConfig::GINAC fmt::fmt kanegen::runtime PRIVATE tomlplusplus::tomlplusplus)

# generate + compile + load a model file at run time (CLI, tests, benchmarks)
set(KANEGEN_JIT_CXX "${CMAKE_CXX_COMPILER}" CACHE STRING "compiler kanegen uses to build models at run time")
add_library(kanegen_jit cli/jit.cpp cli/model_record.cpp)
add_library(kanegen::jit ALIAS kanegen_jit)
target_include_directories(kanegen_jit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_compile_definitions(kanegen_jit PRIVATE
  KANEGEN_JIT_CXX="${KANEGEN_JIT_CXX}"
  KANEGEN_RUNTIME_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/runtime/include")
target_link_libraries(kanegen_jit PUBLIC kanegen::generator kanegen::runtime PRIVATE nlohmann_json::nlohmann_json)

# the kanegen command
add_executable(kanegen
  cli/main.cpp
  cli/cmd_generate.cpp
  cli/cmd_simulate.cpp
  cli/state.cpp
  cli/cmd_eval.cpp
  cli/cmd_linearize.cpp
  cli/cmd_spectral.cpp
  cli/cmd_import.cpp
  cli/cmd_compare.cpp
  cli/cmd_run.cpp
  cli/cmd_match.cpp
  cli/cmd_residuals.cpp
  cli/cmd_diagnose.cpp
  cli/diagnosis.cpp
  cli/diagnosis_file.cpp
  cli/diagnosis_steps.cpp
  cli/diagnosis_text.cpp
  cli/match_runner.cpp
  cli/cmd_synthesize.cpp
  cli/cmd_recording.cpp
  cli/cmd_scale.cpp
  cli/cmd_cache.cpp
  cli/cmd_report.cpp
)
target_link_libraries(kanegen PRIVATE kanegen::jit kanegen::signal kanegen::simulate kanegen::match kanegen::data kanegen::report CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
install(TARGETS kanegen)
