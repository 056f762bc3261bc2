# examples of the signal toolkit; the Alcantara 2022 real-data example (run: alcantara/run OUTDIR)
add_executable(kanegen_alcantara_spectral alcantara/alcantara_spectral.cpp)
target_link_libraries(kanegen_alcantara_spectral PRIVATE kanegen::signal)
