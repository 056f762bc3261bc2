# kanegen biomech: torque generators, activation, passive torques, series elasticity and ground
# contact of the thesis drop-jump model (§5.4.4, §5.4.7-5.4.10, chapter 6). Permissive like the rest
# of the runtime, no GiNaC. The parameters come from scenario files (kanegen::simulate).

kanegen_runtime_library(biomech
  src/torque.cpp
  src/activation.cpp
  src/passive.cpp
  src/contact.cpp
  src/series_elastic.cpp
  src/generators.cpp
  src/derivatives.cpp
)
target_link_libraries(kanegen_biomech PRIVATE fmt::fmt Eigen3::Eigen)

