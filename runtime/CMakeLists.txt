# kanegen runtime: permissive (see runtime/LICENSE); no GiNaC here
add_library(kanegen_runtime
  src/model.cpp
  src/dynamics.cpp
  src/integrate.cpp
  src/cvode_session.cpp
  src/loader.cpp
  src/csv.cpp
)
add_library(kanegen::runtime ALIAS kanegen_runtime)
target_include_directories(kanegen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kanegen_runtime PUBLIC Eigen3::Eigen fmt::fmt
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(kanegen_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

# spectral analysis of accelerations (thesis chapter 4)
add_subdirectory(signal)

# biomechanical subroutines: torque generators, activation, passive torques, ground contact
add_subdirectory(biomech)

# the drop-jump simulation driver (thesis §7.4)
add_subdirectory(simulate)

install(TARGETS kanegen_runtime EXPORT kanegenTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
