# the Whipple bicycle benchmark (run: examples/bicycle/run OUTDIR)
add_executable(kanegen_bicycle_benchmark benchmark.cpp)
target_link_libraries(kanegen_bicycle_benchmark PRIVATE kanegen::generator fmt::fmt)
