// kanegen fit: measures of sampled series the score's components and penalties are made of.
// Each throws std::invalid_argument starting with `who` (the component or penalty) on bad input.
#pragma once

#include <string>

#include "kanegen/fit/score.h"

namespace kanegen::fit::detail {

// s.t and s.v of one size >= 1
void check_series(const Series& s, const std::string& who);

// sim and rec valid and on one time base: same size, times within 1e-9 s
void check_same_base(const Series& sim, const Series& rec, const std::string& who);

// sqrt(mean over samples of (sim.v - rec.v)^2), unit of v; the series on one base
double rms_difference(const Series& sim, const Series& rec);

// the first sample of largest (max) or smallest (min) value: its value (unit of v) and time (s);
// NaN for both if any value is not finite
struct Extremum {
  double value = 0, time = 0;
};
Extremum extremum(const Series& s, Component::Extreme which);

// max |v| (unit of v); NaN if any value is not finite
double peak_magnitude(const Series& s);

}  // namespace kanegen::fit::detail
