# kanegen signal: spectral analysis of impact accelerations (thesis chapter 4), Butterworth
# filtering and cut-off selection (thesis §7.3.1). Permissive like the rest of the runtime.

# KissFFT's header-only C++ template (Debian libkissfft-dev, BSD-3-Clause) gives double precision
find_path(KANEGEN_KISSFFT_INCLUDE_DIR kissfft.hh PATH_SUFFIXES kissfft
  DOC "directory holding kissfft.hh (Debian: libkissfft-dev)")
if(NOT KANEGEN_KISSFFT_INCLUDE_DIR)
  message(FATAL_ERROR "kissfft.hh not found: install libkissfft-dev (apt-get install libkissfft-dev)")
endif()

kanegen_runtime_library(signal
  src/spectrum.cpp
  src/events.cpp
  src/butterworth.cpp
  src/cutoff_selection.cpp
  src/csv_table.cpp
  src/linear_series.cpp
)
target_include_directories(kanegen_signal PRIVATE ${KANEGEN_KISSFFT_INCLUDE_DIR})
