# kanegen simulate: the drop-jump simulation driver (issue 4 item 6): touchdown initial conditions
# (thesis §7.4), torque generators + activation + passive torques + ground contact from
# kanegen::biomech as the model's specified inputs, CVODE (BDF, dense) with root finding on the
# contact points' heights, take-off detection, 1 ms CSV output. Permissive like the runtime.

include(GNUInstallDirs)
add_library(kanegen_simulate
  src/drop_jump.cpp
  src/touchdown.cpp
  src/takeoff.cpp
)
add_library(kanegen::simulate ALIAS kanegen_simulate)
target_include_directories(kanegen_simulate PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(kanegen_simulate PUBLIC cxx_std_17)
target_link_libraries(kanegen_simulate PUBLIC kanegen::runtime kanegen::biomech
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
set_target_properties(kanegen_simulate PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS kanegen_simulate EXPORT kanegenTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
