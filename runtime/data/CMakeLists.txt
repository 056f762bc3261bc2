# kanegen data: readers of recorded movement (OpenSim .trc, .mot/.sto; C3D) into an in-memory
# table of named channels; recordings (channels with provenance, events, subject) and their
# on-disk form; the processing of thesis §7.3 (gap filling, phase-wise Butterworth filtering,
# GRF events, joint centres, sagittal angles, jump height, quintic splines). Permissive like the
# rest of the runtime; no GiNaC. C3D is read here because no C3D library is packaged in Debian
# (ezc3d and BTK are not). toml++ reads recording.toml and processing plans; Eigen's unsupported
# Splines module gives the quintic splines.

kanegen_runtime_library(data
  src/channel_table.cpp
  src/trc.cpp
  src/storage.cpp
  src/storage_write.cpp
  src/c3d.cpp
  src/recording.cpp
  src/recording_write.cpp
  src/recording_read.cpp
  src/gap_fill.cpp
  src/phase_filter.cpp
  src/grf_events.cpp
  src/sagittal.cpp
  src/joint_centres.cpp
  src/joint_angles.cpp
  src/jump_height.cpp
  src/quintic_spline.cpp
  src/processing_read.cpp
  src/processing_apply.cpp
)
target_link_libraries(kanegen_data PUBLIC Eigen3::Eigen kanegen::signal
  PRIVATE kanegen::runtime fmt::fmt tomlplusplus::tomlplusplus)
