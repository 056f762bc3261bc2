#include "kanegen/signal/events.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kanegen::signal {

std::vector<double> resultant(const std::vector<std::vector<double>>& components) {
  if (components.empty()) throw std::invalid_argument("resultant: no components");
  const std::size_t n = components.front().size();
  std::vector<double> r(n, 0.0);
  for (std::size_t j = 0; j < components.size(); ++j) {
    if (components[j].size() != n)
      throw std::invalid_argument("resultant: component " + std::to_string(j) + " has " +
                                  std::to_string(components[j].size()) + " samples, component 0 has " +
                                  std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) r[i] += components[j][i] * components[j][i];
  }
  for (double& v : r) v = std::sqrt(v);
  return r;
}

std::size_t first_rise_above(const std::vector<double>& force, double threshold,
                             std::size_t from) {
  for (std::size_t i = std::max<std::size_t>(from, 1); i < force.size(); ++i)
    if (force[i - 1] <= threshold && force[i] > threshold) return i;
  throw std::invalid_argument("trigger: the force never rises above the threshold " +
                              std::to_string(threshold) + " after sample " + std::to_string(from) +
                              " (of " + std::to_string(force.size()) + ")");
}

std::vector<std::size_t> contact_onsets(const std::vector<double>& force, double threshold,
                                        std::size_t min_contact_samples) {
  if (min_contact_samples < 1)
    throw std::invalid_argument("contact_onsets: min_contact_samples must be at least 1");
  std::vector<std::size_t> onsets;
  std::size_t i = 1;
  while (i < force.size()) {
    // next rise, then the length of the run above threshold
    if (!(force[i - 1] <= threshold && force[i] > threshold)) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < force.size() && force[end] > threshold) ++end;
    if (end - i >= min_contact_samples) onsets.push_back(i);
    i = end + 1;
  }
  return onsets;
}

std::vector<double> extract_window(const std::vector<double>& x, std::size_t start,
                                   std::size_t length) {
  if (start > x.size() || x.size() - start < length)
    throw std::invalid_argument("window of " + std::to_string(length) + " samples from sample " +
                                std::to_string(start) + " runs past the end of the signal (" +
                                std::to_string(x.size()) + " samples)");
  return std::vector<double>(x.begin() + std::ptrdiff_t(start),
                             x.begin() + std::ptrdiff_t(start + length));
}

Peak find_peak(const std::vector<double>& window, double sampling_rate_hz) {
  if (window.empty()) throw std::invalid_argument("find_peak: empty window");
  if (!(sampling_rate_hz > 0)) throw std::invalid_argument("find_peak: sampling rate must be positive");
  Peak peak;
  for (std::size_t i = 0; i < window.size(); ++i)
    if (std::abs(window[i]) > std::abs(window[peak.index])) peak.index = i;
  peak.value = window[peak.index];
  peak.time_s = double(peak.index) / sampling_rate_hz;
  return peak;
}

}  // namespace kanegen::signal
