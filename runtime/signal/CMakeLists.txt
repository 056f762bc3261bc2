# kanegen signal: spectral analysis of impact accelerations (thesis chapter 4), Butterworth
# filtering and cut-off selection (thesis §7.3.1). Permissive like the rest of the runtime.

include(GNUInstallDirs)

# KissFFT's header-only C++ template (Debian libkissfft-dev, BSD-3-Clause) gives double precision
find_path(KANEGEN_KISSFFT_INCLUDE_DIR kissfft.hh PATH_SUFFIXES kissfft
  DOC "directory holding kissfft.hh (Debian: libkissfft-dev)")
if(NOT KANEGEN_KISSFFT_INCLUDE_DIR)
  message(FATAL_ERROR "kissfft.hh not found: install libkissfft-dev (apt-get install libkissfft-dev)")
endif()

add_library(kanegen_signal
  src/spectrum.cpp
  src/events.cpp
  src/butterworth.cpp
  src/cutoff_selection.cpp
  src/csv_table.cpp
)
add_library(kanegen::signal ALIAS kanegen_signal)
target_include_directories(kanegen_signal
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${KANEGEN_KISSFFT_INCLUDE_DIR})
target_compile_features(kanegen_signal PUBLIC cxx_std_17)
set_target_properties(kanegen_signal PROPERTIES POSITION_INDEPENDENT_CODE ON)

install(TARGETS kanegen_signal EXPORT kanegenTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
