# kanegen runtime: permissive (see runtime/LICENSE); no GiNaC here
kanegen_runtime_library(runtime
  src/model.cpp
  src/dynamics.cpp
  src/integrate.cpp
  src/cvode_session.cpp
  src/event_loop.cpp
  src/serial_vector_ops.cpp
  src/loader.cpp
  src/csv.cpp
  src/atomic_file.cpp
)
# SUNDIALS' arithmetic exactly: no a*x + b*y contracted into one fused multiply-add
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/serial_vector_ops.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
target_link_libraries(kanegen_runtime PUBLIC Eigen3::Eigen fmt::fmt
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE ${CMAKE_DL_LIBS})

# spectral analysis of accelerations (thesis chapter 4)
add_subdirectory(signal)

# biomechanical subroutines: torque generators, activation, passive torques, ground contact
add_subdirectory(biomech)

# the drop-jump simulation driver (thesis §7.4)
add_subdirectory(simulate)
add_subdirectory(data)
add_subdirectory(fit)

# an output folder as one self-contained HTML page
add_subdirectory(report)
