# kanegen simulate: the drop-jump simulation driver (issue 4 item 6): touchdown initial conditions
# (thesis §7.4), torque generators + activation + passive torques + ground contact from
# kanegen::biomech as the model's specified inputs, CVODE (BDF, dense) with root finding on the
# contact points' heights, take-off detection, 1 ms CSV output. Permissive like the runtime.

kanegen_runtime_library(simulate
  src/drop_jump.cpp
  src/touchdown.cpp
  src/takeoff.cpp
)
target_link_libraries(kanegen_simulate PUBLIC kanegen::runtime kanegen::biomech
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus)

