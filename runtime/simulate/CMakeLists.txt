# kanegen simulate: scenario files (scenario_file.h) resolved against a model into index tables
# (simulation.h) and simulated through the CVODE event loop: contact elements, torque-generator
# actuators with their activations, passive moments, initial states, take-off, time series and
# summary metrics. Permissive like the runtime.

kanegen_runtime_library(simulate
  src/scenario_file.cpp
  src/resolve.cpp
  src/rhs.cpp
  src/rhs_jacobian.cpp
  src/initial_state.cpp
  src/simulate.cpp
  src/output.cpp
  src/takeoff.cpp
)
target_link_libraries(kanegen_simulate PUBLIC kanegen::runtime kanegen::biomech
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
