# kanegen data: readers of recorded movement (OpenSim .trc, .mot/.sto; C3D) into an in-memory
# table of named channels. Permissive like the rest of the runtime; no GiNaC. C3D is read here
# because no C3D library is packaged in Debian (ezc3d and BTK are not).

kanegen_runtime_library(data
  src/channel_table.cpp
  src/trc.cpp
  src/storage.cpp
  src/c3d.cpp
)
target_link_libraries(kanegen_data PRIVATE fmt::fmt)
