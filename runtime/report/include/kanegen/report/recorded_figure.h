// kanegen report: a recording (docs/recordings.md) beside a simulation: its joint centres or markers
// drawn on the stick figure and its events marked on the time plots, on the simulation's time and
// ground. Conventions:
//   time: the recording's touchdown event is put at the simulation's t = 0, as kanegen match puts it
//     by default (time_zero_event): t = tau - tau_touchdown;
//   plane: the lab's X (forward) and Y (up), OpenSim's and OpenCap's axes, as the simulation's x and y;
//   place: the recorded points are shifted forward or back (not up or down) so that the lowest recorded
//     point at touchdown lies on the lowest simulated one at t = 0 (the first contact point).
#pragma once

#include <string>
#include <vector>

#include "kanegen/data/recording.h"
#include "kanegen/report/document.h"

namespace kanegen::report {

// the recording's points at recording times tau (increasing), interpolated, null outside the
// recording: the right side's joint centres (<joint>_jc_r, hip_jc_r, neck_jc; recordings.md) as the
// chains leg (toe, mtp, heel, ankle, knee, hip), trunk (hip, neck), arm (shoulder, elbow, wrist); else
// every marker (<name>.x, .y, .z) as a point of its own (chain ""); none without either
std::vector<StickPoint> recording_points(const data::Recording& r, const std::vector<double>& tau);

// the x of the lowest point at frame k, NaN when no point has a position there
double lowest_point_x(const std::vector<StickPoint>& points, std::size_t k);

struct RecordedFigure {
  double time_shift_s = 0;       // tau = t + time_shift_s
  double x_offset_m = 0;         // shown x = recorded x + x_offset_m
  std::vector<StickPoint> points;  // at the figure's times, shifted
};

// the recording's points at the simulation's times t (the figure's frames), aligned as above;
// simulated_at_zero: the simulated points at t = 0 (one frame). Throws
// std::runtime_error "source: ..." when the recording has no touchdown event or no points
RecordedFigure recorded_figure(const data::Recording& r, const std::string& source, const std::vector<double>& t,
                               const std::vector<StickPoint>& simulated_at_zero);

// the recording's events on the simulation's time (tau - time_shift_s), labelled "recorded <name>"
std::vector<Event> recorded_events(const data::Recording& r, double time_shift_s);

}  // namespace kanegen::report
