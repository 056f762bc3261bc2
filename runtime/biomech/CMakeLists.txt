# kanegen biomech: torque generators, activation, passive torques, series elasticity and ground
# contact of the thesis drop-jump model (§5.4.4, §5.4.7-5.4.10, chapter 6). Permissive like the rest
# of the runtime; toml++ reads the parameter files (models/drop_jump/data), no GiNaC.

include(GNUInstallDirs)
if(NOT TARGET tomlplusplus::tomlplusplus)
  find_package(tomlplusplus 3 REQUIRED)
endif()
if(NOT TARGET fmt::fmt)
  find_package(fmt 9 REQUIRED)
endif()

add_library(kanegen_biomech
  src/torque.cpp
  src/activation.cpp
  src/passive.cpp
  src/contact.cpp
  src/series_elastic.cpp
  src/generators.cpp
  src/data.cpp
)
add_library(kanegen::biomech ALIAS kanegen_biomech)
target_include_directories(kanegen_biomech PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(kanegen_biomech PUBLIC cxx_std_17)
target_link_libraries(kanegen_biomech PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
set_target_properties(kanegen_biomech PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS kanegen_biomech EXPORT kanegenTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
