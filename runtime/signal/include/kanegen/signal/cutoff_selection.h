// Choosing a low-pass cut-off frequency (thesis §7.3.1): Winter's residual analysis. The
// cumulative-PSD alternative (95 % / 99 % of the power) is cumulative_power_cutoff_hz in
// spectrum.h.
#ifndef KANEGEN_SIGNAL_CUTOFF_SELECTION_H
#define KANEGEN_SIGNAL_CUTOFF_SELECTION_H

#include <vector>

#include "kanegen/signal/butterworth.h"

namespace kanegen::signal {

struct ResidualAnalysisOptions {
  double min_cutoff_hz = 1;    // first cut-off tried (Hz, > 0)
  double max_cutoff_hz = 0;    // last cut-off tried (Hz, < fs/2); 0 means fs/4
  double step_hz = 0.5;        // spacing of the cut-offs tried (Hz, > 0)
  double tail_start_hz = 0;    // the noise line is fitted to cut-offs >= this (Hz);
                               // 0 means the middle of [min_cutoff_hz, max_cutoff_hz]
  CutoffCorrection correction = CutoffCorrection::winter_two_pass;
};

struct ResidualAnalysis {
  std::vector<double> cutoff_hz;     // cut-offs tried (Hz)
  std::vector<double> residual_rms;  // R(fc) = sqrt(mean((x - x_filtered(fc))^2)) (unit of x)
  double tail_start_hz = 0;          // start of the fitted noise tail (Hz)
  double noise_intercept = 0;        // a: the tail line R = a + b fc at fc = 0, the rms of the
                                     // noise passed by the filter (unit of x)
  double noise_slope = 0;            // b (unit of x per Hz)
  double selected_cutoff_hz = 0;     // lowest fc where R(fc) = a, linearly interpolated (Hz)
};

// Winter's (1990/2009 §3.4.4.3) residual analysis of x (>= 3 samples at sampling_rate_hz) with
// the 4th-order zero-lag low-pass: the residual between x and x filtered at each cut-off, a
// straight line fitted by least squares to the noise-dominated tail, and the cut-off where the
// residual falls to the line's intercept (equal signal distortion and noise passed). Throws
// std::invalid_argument on bad options or when the residual never reaches the intercept.
ResidualAnalysis residual_analysis_winter(const std::vector<double>& x, double sampling_rate_hz,
                                          const ResidualAnalysisOptions& options = {});

}  // namespace kanegen::signal

#endif
