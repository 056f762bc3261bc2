# kanegen_runtime_library(<name> <source>...): the library kanegen_<name> (alias kanegen::<name>)
# with the public headers of include/ beside the calling CMakeLists.txt, position-independent
# (generated models are also loaded as shared objects), installed and exported.
include(GNUInstallDirs)
function(kanegen_runtime_library name)
  add_library(kanegen_${name} ${ARGN})
  add_library(kanegen::${name} ALIAS kanegen_${name})
  target_include_directories(kanegen_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(kanegen_${name} PUBLIC cxx_std_17)
  set_target_properties(kanegen_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  install(TARGETS kanegen_${name} EXPORT kanegenTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
