# benchmarks (bench/run builds and runs them with the SymPy baseline)
add_executable(kanegen_bench kanegen_bench.cpp)
target_include_directories(kanegen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kanegen_bench PRIVATE kanegen::jit)
