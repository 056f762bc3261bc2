cmake_minimum_required(VERSION 3.20)
project(kanegen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# a project that adds kanegen with add_subdirectory keeps its own build type and flags, and gets
# neither the repository's models nor its tests and benchmarks
if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
  endif()
  # -O2 is the optimisation level the benchmarks are quoted at
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)
endif()

option(KANEGEN_BUILD_GENERATOR "build the GiNaC-based generator and the kanegen CLI" ON)
option(KANEGEN_BUILD_MODELS "build the repository's models (models/)" ${PROJECT_IS_TOP_LEVEL})
option(KANEGEN_BUILD_TESTS "build the tests" ${PROJECT_IS_TOP_LEVEL})
option(KANEGEN_BUILD_BENCH "build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(KANEGEN_USE_CCACHE "use ccache when available" ON)

if(KANEGEN_USE_CCACHE)
  find_program(KANEGEN_CCACHE ccache)
  if(KANEGEN_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${KANEGEN_CCACHE})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KanegenLibrary)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(fmt 9 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(runtime)
if(KANEGEN_BUILD_GENERATOR)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
  find_package(CLI11 REQUIRED)
  add_subdirectory(generator)
  include(KanegenAddModel)
  if(KANEGEN_BUILD_MODELS)
    add_subdirectory(models)
  endif()
endif()

if(KANEGEN_BUILD_TESTS AND KANEGEN_BUILD_GENERATOR AND KANEGEN_BUILD_MODELS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(examples/bicycle)
  add_subdirectory(tests)
endif()
if(KANEGEN_BUILD_BENCH AND KANEGEN_BUILD_GENERATOR AND KANEGEN_BUILD_MODELS)
  add_subdirectory(bench)
endif()

# package config for users: find_package(kanegen) -> kanegen::runtime, kanegen_add_model()
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kanegenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
configure_package_config_file(cmake/kanegenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kanegenConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kanegen
  PATH_VARS CMAKE_INSTALL_BINDIR)
install(EXPORT kanegenTargets NAMESPACE kanegen:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kanegen)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kanegenConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/kanegenConfigVersion.cmake
  cmake/KanegenAddModel.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kanegen)
