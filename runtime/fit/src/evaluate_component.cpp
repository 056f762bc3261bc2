// kanegen fit: the value of a score component: leaves from a channel pair or a scalar pair, groups
// as the weighted RMS of their children.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "evaluate.h"
#include "measures.h"

namespace kanegen::fit::detail {
namespace {

std::string who(const Component& k) { return fmt::format("score component '{}'", k.name); }

const std::pair<Series, Series>& channel_pair(const Component& k, const std::string& name, const Comparison& c) {
  auto it = c.channels.find(name);
  if (it == c.channels.end())
    throw std::invalid_argument(fmt::format("{}: the comparison has no channel '{}'", who(k), name));
  check_same_base(it->second.first, it->second.second, fmt::format("{}, channel '{}'", who(k), name));
  return it->second;
}

double scalar_of(const Component& k, const std::map<std::string, double>& m, const char* side) {
  auto it = m.find(k.channel);
  if (it == m.end())
    throw std::invalid_argument(fmt::format("{}: the comparison has no {} scalar '{}'", who(k), side, k.channel));
  return it->second;
}

// the scale, divided by the recorded peak magnitude of scale_by_peak_of when given
double factor(const Component& k, const Comparison& c) {
  if (k.scale_by_peak_of.empty()) return k.scale;
  const double peak = peak_magnitude(channel_pair(k, k.scale_by_peak_of, c).second);
  if (peak == 0)
    throw std::invalid_argument(fmt::format("{}: recorded channel '{}' is 0 throughout, no peak to scale by",
                                            who(k), k.scale_by_peak_of));
  return k.scale / peak;
}

// a peak_value, peak_time or scalar leaf's signed difference, times its scale
double signed_leaf_difference(const Component& k, const Comparison& c) {
  using K = Component::Kind;
  if (k.kind == K::scalar)
    return (scalar_of(k, c.simulated_scalars, "simulated") - scalar_of(k, c.recorded_scalars, "recorded")) * k.scale;
  const auto& [sim, rec] = channel_pair(k, k.channel, c);
  const Extremum s = extremum(sim, k.extreme), r = extremum(rec, k.extreme);
  if (k.kind == K::peak_value) return (s.value - r.value) * factor(k, c);
  return (s.time - r.time) * k.scale;
}

double leaf_value(const Component& k, const Comparison& c) {
  if (k.kind != Component::Kind::rms) return std::abs(signed_leaf_difference(k, c));
  const auto& [sim, rec] = channel_pair(k, k.channel, c);
  return rms_difference(sim, rec) * factor(k, c);
}

// sqrt(sum w_i c_i^2 / sum w_i)
double weighted_rms(const std::vector<ComponentValue>& of, const std::vector<double>& weights) {
  double sum = 0, wsum = 0;
  for (std::size_t i = 0; i < of.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    sum += w * of[i].value * of[i].value;
    wsum += w;
  }
  return std::sqrt(sum / wsum);
}

}  // namespace

ComponentValue evaluate_component(const Component& k, const Comparison& c) {
  ComponentValue out{k.name, k.kind, 0, {}};
  if (k.kind != Component::Kind::rms_of) {
    out.value = leaf_value(k, c);
    return out;
  }
  for (const Component& child : k.of) out.of.push_back(evaluate_component(child, c));
  out.value = weighted_rms(out.of, k.weights);
  return out;
}

void add_residuals(const Component& k, const Comparison& c, double share, std::vector<std::vector<double>>& out) {
  using K = Component::Kind;
  if (k.kind == K::rms_of) {
    double wsum = 0;
    for (std::size_t i = 0; i < k.of.size(); ++i) wsum += k.weights.empty() ? 1.0 : k.weights[i];
    for (std::size_t i = 0; i < k.of.size(); ++i)
      add_residuals(k.of[i], c, share * (k.weights.empty() ? 1.0 : k.weights[i]) / wsum, out);
    return;
  }
  if (k.kind != K::rms) {
    out.push_back({std::sqrt(share) * signed_leaf_difference(k, c)});
    return;
  }
  const auto& [sim, rec] = channel_pair(k, k.channel, c);
  const double w = std::sqrt(share / static_cast<double>(sim.v.size())) * factor(k, c);
  std::vector<double> r(sim.v.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = w * (sim.v[i] - rec.v[i]);
  out.push_back(std::move(r));
}

}  // namespace kanegen::fit::detail
