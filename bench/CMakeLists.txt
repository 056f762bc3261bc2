# benchmarks (bench/run builds and runs them with the SymPy baseline)
add_executable(kanegen_bench kanegen_bench.cpp)
target_include_directories(kanegen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# the scenario simulation against the reference driver of tests/reference (same data, same trajectory)
if(NOT TARGET kanegen_legacy_drop_jump)
  add_library(kanegen_legacy_drop_jump STATIC
    ${PROJECT_SOURCE_DIR}/tests/reference/legacy_drop_jump/legacy_drop_jump.cpp
    ${PROJECT_SOURCE_DIR}/tests/reference/legacy_drop_jump/legacy_touchdown.cpp)
  target_include_directories(kanegen_legacy_drop_jump PUBLIC ${PROJECT_SOURCE_DIR}/tests/reference/legacy_drop_jump)
  target_link_libraries(kanegen_legacy_drop_jump PUBLIC kanegen::simulate PRIVATE fmt::fmt)
endif()
target_link_libraries(kanegen_bench PRIVATE kanegen::jit kanegen::simulate kanegen_legacy_drop_jump)
target_compile_definitions(kanegen_bench PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
