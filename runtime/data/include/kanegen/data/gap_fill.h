// Filling short gaps (runs of NaN) in a uniformly sampled channel, as thesis §7.3.1 does for
// marker trajectories: gaps of at most a few frames are interpolated, longer ones are reported
// and left missing (never invented). Gaps touching either end of the record are not filled: there
// is nothing on one side to interpolate from.
#ifndef KANEGEN_DATA_GAP_FILL_H
#define KANEGEN_DATA_GAP_FILL_H

#include <cstddef>
#include <string>
#include <vector>

namespace kanegen::data {

enum class GapInterpolation {
  // the cubic through the two valid samples on each side of the gap (Lagrange form on the sample
  // indices): exact for any cubic, like a spline fill over a short gap. Falls back to linear when
  // a side has only one valid sample before another gap or the record's end.
  cubic,
  linear,  // the straight line between the samples either side of the gap
};

// one run of missing samples
struct Gap {
  std::size_t first = 0;   // index of its first missing sample
  std::size_t length = 0;  // number of missing samples
  bool filled = false;     // interpolated (length <= max_gap and inside the record)
  bool at_edge = false;    // touches the first or the last sample (never filled)
};

// fills the gaps of v (n samples, uniform spacing) no longer than max_gap samples; returns
// every gap found, filled or not, in order
std::vector<Gap> fill_gaps(std::vector<double>& v, std::size_t max_gap,
                           GapInterpolation method = GapInterpolation::cubic);

// "cubic" or "linear"; the inverse parses (throws std::invalid_argument on other text)
std::string to_string(GapInterpolation method);
GapInterpolation gap_interpolation_from(const std::string& text);

// a one-line account of the result, e.g. "gap fill (cubic, <= 3 samples): 1 filled; not
// filled: 12 samples from index 40"
std::string describe_gaps(const std::vector<Gap>& gaps, std::size_t max_gap, GapInterpolation method);

}  // namespace kanegen::data

#endif
