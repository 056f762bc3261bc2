#include "kanegen/data/phase_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kanegen/signal/butterworth.h"
#include "kanegen/signal/spectrum.h"

namespace kanegen::data {

namespace {

// x[begin, end) low-passed, NaN-separated runs filtered one by one
void filter_phase(const std::vector<double>& x, double rate_hz, double cutoff_hz, std::size_t begin, std::size_t end,
                  std::vector<double>& out) {
  for (std::size_t i = begin; i < end;) {
    if (std::isnan(x[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < end && !std::isnan(x[j])) ++j;
    if (j - i >= 3) {
      const std::vector<double> run(x.begin() + static_cast<std::ptrdiff_t>(i), x.begin() + static_cast<std::ptrdiff_t>(j));
      const auto y = signal::butterworth_lowpass_zero_lag(run, rate_hz, cutoff_hz);
      std::copy(y.begin(), y.end(), out.begin() + static_cast<std::ptrdiff_t>(i));
    }
    i = j;
  }
}

}  // namespace

double choose_cutoff(const std::vector<double>& x, double rate_hz, std::size_t first, std::size_t last,
                     const CutoffChoice& choice) {
  if (choice.method == CutoffMethod::given) return choice.cutoff_hz;
  if (last > x.size() || last < first + 8) throw std::invalid_argument("cut-off selection needs >= 8 samples in its window");
  const std::vector<double> w(x.begin() + static_cast<std::ptrdiff_t>(first), x.begin() + static_cast<std::ptrdiff_t>(last));
  for (const double s : w)
    if (std::isnan(s)) throw std::invalid_argument("cut-off selection window holds missing samples");
  if (choice.method == CutoffMethod::residual) return signal::residual_analysis_winter(w, rate_hz, choice.residual).selected_cutoff_hz;
  const auto spectrum = signal::power_spectrum(signal::remove_mean_and_trend(w), rate_hz);
  return signal::cumulative_power_cutoff_hz(spectrum, choice.power_fraction);
}

std::vector<double> lowpass_in_phases(const std::vector<double>& x, double rate_hz, double cutoff_hz,
                                      const std::vector<std::size_t>& boundaries) {
  std::vector<std::size_t> cuts{0};
  for (const auto b : boundaries)
    if (b > cuts.back() && b < x.size()) cuts.push_back(b);
  cuts.push_back(x.size());
  std::vector<double> out = x;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) filter_phase(x, rate_hz, cutoff_hz, cuts[k], cuts[k + 1], out);
  return out;
}

std::string to_string(CutoffMethod method) {
  switch (method) {
    case CutoffMethod::given: return "given";
    case CutoffMethod::residual: return "residual";
    case CutoffMethod::cumulative_psd: return "cumulative_psd";
  }
  return "given";
}

CutoffMethod cutoff_method_from(const std::string& text) {
  if (text == "given") return CutoffMethod::given;
  if (text == "residual") return CutoffMethod::residual;
  if (text == "cumulative_psd") return CutoffMethod::cumulative_psd;
  throw std::invalid_argument("cut-off method '" + text + "' is not 'given', 'residual' or 'cumulative_psd'");
}

}  // namespace kanegen::data
