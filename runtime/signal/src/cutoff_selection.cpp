#include "kanegen/signal/cutoff_selection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kanegen::signal {

ResidualAnalysis residual_analysis_winter(const std::vector<double>& x, double sampling_rate_hz,
                                          const ResidualAnalysisOptions& options) {
  if (!(sampling_rate_hz > 0))
    throw std::invalid_argument("residual analysis: sampling rate must be positive");
  const double max_cutoff =
      options.max_cutoff_hz > 0 ? options.max_cutoff_hz : 0.25 * sampling_rate_hz;
  if (!(options.min_cutoff_hz > 0 && options.min_cutoff_hz < max_cutoff &&
        max_cutoff < 0.5 * sampling_rate_hz && options.step_hz > 0))
    throw std::invalid_argument("residual analysis: need 0 < min cut-off < max cut-off < fs/2 "
                                "and a positive step");
  ResidualAnalysis result;
  result.tail_start_hz = options.tail_start_hz > 0 ? options.tail_start_hz
                                                   : 0.5 * (options.min_cutoff_hz + max_cutoff);

  // residual R(fc) = rms(x - lowpass(x, fc)) at each cut-off
  const double slack = 1e-9 * options.step_hz;
  const std::size_t steps =
      std::size_t(std::floor((max_cutoff - options.min_cutoff_hz) / options.step_hz + 1e-9));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double fc = options.min_cutoff_hz + double(i) * options.step_hz;
    const std::vector<double> smooth =
        butterworth_lowpass_zero_lag(x, sampling_rate_hz, fc, options.correction);
    double sum = 0;
    for (std::size_t j = 0; j < x.size(); ++j) sum += (x[j] - smooth[j]) * (x[j] - smooth[j]);
    result.cutoff_hz.push_back(fc);
    result.residual_rms.push_back(std::sqrt(sum / double(x.size())));
  }

  // least-squares line R = a + b fc through the tail
  double n = 0, sf = 0, sr = 0, sff = 0, sfr = 0;
  for (std::size_t i = 0; i < result.cutoff_hz.size(); ++i) {
    if (result.cutoff_hz[i] < result.tail_start_hz - slack) continue;
    const double f = result.cutoff_hz[i], r = result.residual_rms[i];
    n += 1;
    sf += f;
    sr += r;
    sff += f * f;
    sfr += f * r;
  }
  if (n < 2)
    throw std::invalid_argument("residual analysis: fewer than 2 cut-offs in the tail from " +
                                std::to_string(result.tail_start_hz) + " Hz");
  result.noise_slope = (n * sfr - sf * sr) / (n * sff - sf * sf);
  result.noise_intercept = (sr - result.noise_slope * sf) / n;

  // lowest cut-off where the residual falls to the intercept, interpolated between tried ones
  const auto& f = result.cutoff_hz;
  const auto& r = result.residual_rms;
  const double a = result.noise_intercept;
  if (r.front() <= a) {
    result.selected_cutoff_hz = f.front();
    return result;
  }
  for (std::size_t i = 1; i < f.size(); ++i) {
    if (r[i] <= a) {
      result.selected_cutoff_hz = f[i - 1] + (f[i] - f[i - 1]) * (r[i - 1] - a) / (r[i - 1] - r[i]);
      return result;
    }
  }
  throw std::invalid_argument("residual analysis: the residual never falls to the noise "
                              "intercept " + std::to_string(a) + " below " +
                              std::to_string(max_cutoff) + " Hz");
}

}  // namespace kanegen::signal
