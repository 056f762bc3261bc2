// A processing plan: the steps of thesis §7.3 read from a TOML file and applied to a recording in
// order, each recorded in the provenance of the channels it makes or changes. The file is a list
// of [[step]] tables, each with `op` and that op's keys (docs/recordings.md):
//   op = "fill_gaps"        channels (patterns, default ["*"]), max_gap_samples (3),
//                           method ("cubic" | "linear")
//   op = "grf_events"       force (channel names, summed into "grf_vertical"), threshold_n (10),
//                           min_contact_samples (1), min_flight_samples (1): events touchdown,
//                           takeoff, landing
//   op = "lowpass"          channels (patterns), cutoff_hz, or method ("residual" |
//                           "cumulative_psd") with power_fraction (0.95); split_at (event names,
//                           default ["touchdown", "takeoff"] where present)
//   op = "joint_centres"    marker_set ("opencap"), leg_length_m, or leg_length_samples
//                           ([first, last), default [0, 20]: standing on the box)
//   op = "sagittal_angles"  frame ("opensim"), rear_foot_angle_rad (the model's 0.888189)
// Patterns match channel names with '*' (any run) and '?' (one character).
#ifndef KANEGEN_DATA_PROCESSING_H
#define KANEGEN_DATA_PROCESSING_H

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kanegen/data/recording.h"

namespace kanegen::data {

struct ProcessingStep {
  std::string op;
  std::string where;                    // "file:line:col" of its [[step]] table, for messages
  std::vector<std::string> channels{"*"};
  std::size_t max_gap_samples = 3;
  std::string method;                   // fill_gaps: cubic/linear; lowpass: given/residual/cumulative_psd
  std::vector<std::string> force;
  double threshold_n = 10;
  std::size_t min_contact_samples = 1;
  std::size_t min_flight_samples = 1;
  double cutoff_hz = 0;
  double power_fraction = 0.95;
  std::optional<std::vector<std::string>> split_at;
  std::string marker_set = "opencap";
  std::optional<double> leg_length_m;
  std::size_t leg_length_first = 0, leg_length_last = 20;
  std::string frame = "opensim";
  double rear_foot_angle_rad = 0.888189;
};

struct ProcessingPlan {
  std::string source;
  std::vector<ProcessingStep> steps;
};

// reads a plan; throws DataError "file:line:col: what" for TOML errors, an unknown op or key, a
// mistyped value, a lowpass step with neither cutoff_hz nor a selection method
ProcessingPlan read_processing_plan(const std::string& path);

// applies every step to r in order; returns one line per step saying what it did. Throws
// DataError "<step where>: step k (op): what" when a step cannot be applied (missing channel,
// no contact in the force, ...)
std::vector<std::string> apply_processing(Recording& r, const ProcessingPlan& plan);

// true when name matches pattern ('*' any run, '?' one character)
bool matches_pattern(const std::string& pattern, const std::string& name);

}  // namespace kanegen::data

#endif
