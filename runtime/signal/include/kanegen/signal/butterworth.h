// Zero-lag Butterworth filters as in Winter (2009, §3.4.4): a 2nd-order digital Butterworth
// section (bilinear transform with frequency pre-warping) run forward and then backward, which
// gives a 4th-order, zero-phase filter whose magnitude is the square of the section's.
//
// Cut-off correction (Winter 2009, eq 3.23 ff.): two passes move the -3 dB point of the combined
// filter. With CutoffCorrection::winter_two_pass (the default) the section is designed at the
// corrected pre-warped frequency, tan(pi f_design/fs) = tan(pi fc/fs) / C for low-pass and
// tan(pi fc/fs) * C for high-pass, C = (2^(1/2) - 1)^(1/4) = 0.802, so that the combined filter is
// -3 dB (gain 1/sqrt 2) at the requested fc. With CutoffCorrection::none each pass is -3 dB at fc
// and the combined filter is -6 dB there.
#ifndef KANEGEN_SIGNAL_BUTTERWORTH_H
#define KANEGEN_SIGNAL_BUTTERWORTH_H

#include <vector>

namespace kanegen::signal {

enum class CutoffCorrection {
  winter_two_pass,  // combined forward-backward filter is -3 dB at the requested cut-off
  none,             // each pass is -3 dB at the requested cut-off
};

// Winter's two-pass correction factor C = (2^(1/passes) - 1)^(1/4) for a 2nd-order section
// (0.802 for passes = 2)
double winter_cutoff_correction(int passes = 2);

// one biquad section, direct form II transposed:
// y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

// 2nd-order Butterworth low-pass / high-pass sections for the zero-lag filters below.
// cutoff_hz in (0, fs/2), sampling_rate_hz > 0; throws std::invalid_argument otherwise.
Biquad butterworth_lowpass_section(double cutoff_hz, double sampling_rate_hz,
                                   CutoffCorrection correction = CutoffCorrection::winter_two_pass);
Biquad butterworth_highpass_section(double cutoff_hz, double sampling_rate_hz,
                                    CutoffCorrection correction = CutoffCorrection::winter_two_pass);

// gain |H(e^{i 2 pi f/fs})| of one pass of a section at frequency_hz (Hz)
double section_gain(const Biquad& section, double frequency_hz, double sampling_rate_hz);

// x filtered forward then backward by `section` (zero phase, gain |H|^2). The ends are extended by
// odd reflection (min(9, N-1) samples) and each pass starts from the section's steady state for
// the first sample, which keeps end transients small. x needs >= 3 samples.
std::vector<double> filter_forward_backward(const Biquad& section, const std::vector<double>& x);

// 4th-order zero-lag Butterworth filters of x (samples at sampling_rate_hz, any unit)
std::vector<double> butterworth_lowpass_zero_lag(
    const std::vector<double>& x, double sampling_rate_hz, double cutoff_hz,
    CutoffCorrection correction = CutoffCorrection::winter_two_pass);
std::vector<double> butterworth_highpass_zero_lag(
    const std::vector<double>& x, double sampling_rate_hz, double cutoff_hz,
    CutoffCorrection correction = CutoffCorrection::winter_two_pass);
// band-pass = zero-lag low-pass at high_hz followed by zero-lag high-pass at low_hz
// (0 < low_hz < high_hz < fs/2), e.g. the 9-23 Hz soft-tissue band of thesis §7.5.4
std::vector<double> butterworth_bandpass_zero_lag(
    const std::vector<double>& x, double sampling_rate_hz, double low_hz, double high_hz,
    CutoffCorrection correction = CutoffCorrection::winter_two_pass);

}  // namespace kanegen::signal

#endif
