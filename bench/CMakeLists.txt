# benchmarks (bench/run builds and runs them with the SymPy baseline)
add_executable(kanegen_bench kanegen_bench.cpp)
target_include_directories(kanegen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_bench PRIVATE kanegen::jit kanegen::simulate kanegen::biomech
  kanegen::model_drop_jump_compliant kanegen::model_drop_jump_pin)
target_compile_definitions(kanegen_bench PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
