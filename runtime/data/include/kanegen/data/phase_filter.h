// Low-pass filtering of recorded channels as thesis §7.3.1 does it: a 4th-order zero-lag
// Butterworth (runtime/signal: a 2nd-order section run forward and backward, cut-off corrected so
// the pair is -3 dB at fc) applied separately to each phase of the movement (before touchdown,
// contact, after take-off) so that the landing impact is not smeared across the boundary. The
// cut-off is given, or chosen by Winter's residual analysis or by the cumulative power spectrum
// (95 % or 99 % of the power), each computed over the contact phase as the thesis does.
#ifndef KANEGEN_DATA_PHASE_FILTER_H
#define KANEGEN_DATA_PHASE_FILTER_H

#include <cstddef>
#include <string>
#include <vector>

#include "kanegen/signal/cutoff_selection.h"

namespace kanegen::data {

enum class CutoffMethod {
  given,           // CutoffChoice::cutoff_hz
  residual,        // Winter's residual analysis (signal::residual_analysis_winter)
  cumulative_psd,  // lowest frequency below which power_fraction of the power lies, mean and
                   // least-squares trend removed first (signal::cumulative_power_cutoff_hz)
};

struct CutoffChoice {
  CutoffMethod method = CutoffMethod::given;
  double cutoff_hz = 12;        // used by `given` (Hz)
  double power_fraction = 0.95; // used by `cumulative_psd` (0 < f <= 1)
  signal::ResidualAnalysisOptions residual;  // used by `residual`
};

// the cut-off (Hz) for samples x[first, last) of a channel sampled at rate_hz (>= 8 samples in
// the window, no NaN there); throws std::invalid_argument otherwise
double choose_cutoff(const std::vector<double>& x, double rate_hz, std::size_t first, std::size_t last,
                     const CutoffChoice& choice);

// x (n samples at rate_hz) low-passed at cutoff_hz, each phase [0, b0), [b0, b1), ..., [bk, n)
// filtered on its own (boundaries increasing, <= n; duplicates and 0 or n ignored). Inside a
// phase, runs separated by NaN (unfilled gaps) are filtered separately and the NaN kept; a run of
// fewer than 3 samples is copied unfiltered.
std::vector<double> lowpass_in_phases(const std::vector<double>& x, double rate_hz, double cutoff_hz,
                                      const std::vector<std::size_t>& boundaries);

// "given", "residual", "cumulative_psd"; the inverse throws std::invalid_argument on other text
std::string to_string(CutoffMethod method);
CutoffMethod cutoff_method_from(const std::string& text);

}  // namespace kanegen::data

#endif
