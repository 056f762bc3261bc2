// Time-domain steps around the spectra (thesis §4.3.2, Tables 4.1-4.2): resultants of axis
// components, contact triggers from the vertical ground reaction force, windows, peaks.
#ifndef KANEGEN_SIGNAL_EVENTS_H
#define KANEGEN_SIGNAL_EVENTS_H

#include <cstddef>
#include <vector>

namespace kanegen::signal {

// resultant sqrt(sum_j c_j[i]^2) of axis components (>= 1 components, all the same length, any
// unit); throws std::invalid_argument on no components or differing lengths
std::vector<double> resultant(const std::vector<std::vector<double>>& components);

// first sample i >= from (and i >= 1) where force rises above threshold: force[i-1] <= threshold
// < force[i] (thesis §4.3.2: first time point the vertical GRF rose above 10 N). force in any
// unit, threshold in the same unit. A record that starts above the threshold has no rise at
// sample 0. Throws std::invalid_argument if there is no such sample.
std::size_t first_rise_above(const std::vector<double>& force, double threshold,
                             std::size_t from = 0);

// every contact onset: a rise above threshold (as first_rise_above) after which the force stays
// above threshold for at least min_contact_samples (>= 1) samples. Short excursions over the
// threshold (noise in flight) are skipped. Sample indices in increasing order.
std::vector<std::size_t> contact_onsets(const std::vector<double>& force, double threshold,
                                        std::size_t min_contact_samples);

// samples [start, start + length) of x; throws std::invalid_argument if they are not all in x
std::vector<double> extract_window(const std::vector<double>& x, std::size_t start,
                                   std::size_t length);

// the sample of greatest magnitude in a window
struct Peak {
  std::size_t index = 0;  // sample in the window (0 = window start)
  double time_s = 0;      // index / fs (s after the window start)
  double value = 0;       // x[index], with its sign (unit of x)
};

// peak of a window (>= 1 samples) sampled at sampling_rate_hz (> 0); the first of equal peaks.
// For resultants (>= 0) this is the peak resultant acceleration of Table 4.1.
Peak find_peak(const std::vector<double>& window, double sampling_rate_hz);

// latency of a site's peak after the reference site's peak (s), Table 4.2: site - reference
inline double peak_latency_s(const Peak& site, const Peak& reference) {
  return site.time_s - reference.time_s;
}

}  // namespace kanegen::signal

#endif
