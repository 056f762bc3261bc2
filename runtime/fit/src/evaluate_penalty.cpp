// kanegen fit: the value of a penalty from a simulated scalar or the samples of a simulated channel.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "evaluate.h"
#include "measures.h"

namespace kanegen::fit::detail {
namespace {

std::string who(const Penalty& p) { return fmt::format("score penalty '{}'", p.name); }

// the raw values x the penalty reads: the scalar, or the channel's samples
std::vector<double> raw_values(const Penalty& p, const Comparison& c) {
  if (!p.scalar.empty()) {
    auto it = c.simulated_scalars.find(p.scalar);
    if (it == c.simulated_scalars.end())
      throw std::invalid_argument(fmt::format("{}: the comparison has no simulated scalar '{}'", who(p), p.scalar));
    return {it->second};
  }
  const Series* s = nullptr;
  if (auto it = c.simulated_only.find(p.channel); it != c.simulated_only.end()) s = &it->second;
  else if (auto jt = c.channels.find(p.channel); jt != c.channels.end()) s = &jt->second.first;
  if (!s) throw std::invalid_argument(fmt::format("{}: the comparison has no simulated channel '{}'", who(p), p.channel));
  check_series(*s, fmt::format("{}, channel '{}'", who(p), p.channel));
  return s->v;
}

// what the penalty measures in one value m: m (or |m|) for over_limit and per_unit, the excursion
// outside [lo, hi] (negative inside) for outside_range
double measure(const Penalty& p, double m) {
  if (p.kind == Penalty::Kind::outside_range) return std::max(p.lo - m, m - p.hi);
  return p.absolute ? std::abs(m) : m;
}

}  // namespace

PenaltyValue evaluate_penalty(const Penalty& p, const Comparison& c) {
  PenaltyValue out{p.name, p.kind, -std::numeric_limits<double>::infinity(), 0, p.limit, p.lo, p.hi};
  for (double x : raw_values(p, c)) {
    const double m = measure(p, p.scale * x + p.offset);
    if (!std::isfinite(m)) {
      out.measured = out.value = std::numeric_limits<double>::quiet_NaN();
      return out;
    }
    out.measured = std::max(out.measured, m);
  }
  if (p.kind == Penalty::Kind::outside_range) out.measured = std::max(0.0, out.measured);
  const double threshold = p.kind == Penalty::Kind::over_limit ? p.limit : 0.0;
  out.value = p.weight * std::max(0.0, out.measured - threshold);
  return out;
}

}  // namespace kanegen::fit::detail
