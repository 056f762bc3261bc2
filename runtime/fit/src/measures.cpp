// kanegen fit: measures of sampled series (RMS difference, extrema, peak magnitude).
#include "measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen::fit::detail {

void check_series(const Series& s, const std::string& who) {
  if (s.t.size() != s.v.size())
    throw std::invalid_argument(fmt::format("{}: {} times but {} values", who, s.t.size(), s.v.size()));
  if (s.t.empty()) throw std::invalid_argument(fmt::format("{}: the series is empty", who));
}

void check_same_base(const Series& sim, const Series& rec, const std::string& who) {
  check_series(sim, who + " (simulated)");
  check_series(rec, who + " (recorded)");
  if (sim.t.size() != rec.t.size())
    throw std::invalid_argument(fmt::format("{}: simulated has {} samples, recorded {}; resample the "
                                            "recording at the simulation's times", who, sim.t.size(), rec.t.size()));
  for (std::size_t i = 0; i < sim.t.size(); ++i)
    if (!(std::abs(sim.t[i] - rec.t[i]) <= 1e-9))
      throw std::invalid_argument(fmt::format("{}: sample {} at t = {} s simulated but {} s recorded; resample "
                                              "the recording at the simulation's times", who, i, sim.t[i], rec.t[i]));
}

double rms_difference(const Series& sim, const Series& rec) {
  double sum = 0;
  for (std::size_t i = 0; i < sim.v.size(); ++i) sum += (sim.v[i] - rec.v[i]) * (sim.v[i] - rec.v[i]);
  return std::sqrt(sum / static_cast<double>(sim.v.size()));
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool all_finite(const std::vector<double>& x) {
  return std::all_of(x.begin(), x.end(), [](double e) { return std::isfinite(e); });
}

}  // namespace

Extremum extremum(const Series& s, Component::Extreme which) {
  if (!all_finite(s.v)) return {kNaN, kNaN};
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.v.size(); ++i) {
    const bool better = which == Component::Extreme::max ? s.v[i] > s.v[best] : s.v[i] < s.v[best];
    if (better) best = i;
  }
  return {s.v[best], s.t[best]};
}

double peak_magnitude(const Series& s) {
  if (!all_finite(s.v)) return kNaN;
  double peak = 0;
  for (double x : s.v) peak = std::max(peak, std::abs(x));
  return peak;
}

}  // namespace kanegen::fit::detail
