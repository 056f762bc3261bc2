#include "kanegen/signal/butterworth.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace kanegen::signal {

namespace {

const double pi = 3.14159265358979323846;

// pre-warped cut-off K = tan(pi f_design / fs) of a section, with Winter's correction
double prewarped_cutoff(double cutoff_hz, double sampling_rate_hz, CutoffCorrection correction,
                        bool lowpass) {
  if (!(sampling_rate_hz > 0) || !std::isfinite(sampling_rate_hz))
    throw std::invalid_argument("Butterworth: sampling rate must be positive");
  if (!(cutoff_hz > 0 && cutoff_hz < 0.5 * sampling_rate_hz))
    throw std::invalid_argument("Butterworth: cut-off " + std::to_string(cutoff_hz) +
                                " Hz must lie between 0 and the Nyquist frequency " +
                                std::to_string(0.5 * sampling_rate_hz) + " Hz");
  const double k = std::tan(pi * cutoff_hz / sampling_rate_hz);
  if (correction == CutoffCorrection::none) return k;
  const double c = winter_cutoff_correction(2);
  return lowpass ? k / c : k * c;
}

// one pass of a section in direct form II transposed, from state (z1, z2)
void run_section(const Biquad& s, std::vector<double>& x, double z1, double z2) {
  for (double& v : x) {
    const double y = s.b0 * v + z1;
    z1 = s.b1 * v - s.a1 * y + z2;
    z2 = s.b2 * v - s.a2 * y;
    v = y;
  }
}

// steady state (z1, z2) of the section for a constant unit input
std::pair<double, double> unit_steady_state(const Biquad& s) {
  const double gain = (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2);
  const double z2 = s.b2 - s.a2 * gain;
  const double z1 = s.b1 - s.a1 * gain + z2;
  return {z1, z2};
}

}  // namespace

double winter_cutoff_correction(int passes) {
  if (passes < 1) throw std::invalid_argument("winter_cutoff_correction: passes must be >= 1");
  return std::pow(std::pow(2.0, 1.0 / passes) - 1.0, 0.25);
}

Biquad butterworth_lowpass_section(double cutoff_hz, double sampling_rate_hz,
                                   CutoffCorrection correction) {
  // bilinear transform of 1 / (s^2 + sqrt2 s + 1) at pre-warped cut-off K
  const double k = prewarped_cutoff(cutoff_hz, sampling_rate_hz, correction, true);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  Biquad s;
  s.b0 = k * k * norm;
  s.b1 = 2 * s.b0;
  s.b2 = s.b0;
  s.a1 = 2 * (k * k - 1) * norm;
  s.a2 = (1 - std::sqrt(2.0) * k + k * k) * norm;
  return s;
}

Biquad butterworth_highpass_section(double cutoff_hz, double sampling_rate_hz,
                                    CutoffCorrection correction) {
  // bilinear transform of s^2 / (s^2 + sqrt2 s + 1) at pre-warped cut-off K
  const double k = prewarped_cutoff(cutoff_hz, sampling_rate_hz, correction, false);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  Biquad s;
  s.b0 = norm;
  s.b1 = -2 * norm;
  s.b2 = norm;
  s.a1 = 2 * (k * k - 1) * norm;
  s.a2 = (1 - std::sqrt(2.0) * k + k * k) * norm;
  return s;
}

double section_gain(const Biquad& s, double frequency_hz, double sampling_rate_hz) {
  const std::complex<double> z1 = std::polar(1.0, -2 * pi * frequency_hz / sampling_rate_hz);
  const std::complex<double> num = s.b0 + s.b1 * z1 + s.b2 * z1 * z1;
  const std::complex<double> den = 1.0 + s.a1 * z1 + s.a2 * z1 * z1;
  return std::abs(num / den);
}

std::vector<double> filter_forward_backward(const Biquad& section, const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 3)
    throw std::invalid_argument("zero-lag filter: signal needs at least 3 samples, has " +
                                std::to_string(n));
  for (double v : x)
    if (!std::isfinite(v)) throw std::invalid_argument("zero-lag filter: signal holds a non-finite value");

  // odd reflection about the end samples: 2 x[0] - x[pad..1], x, 2 x[n-1] - x[n-2..n-1-pad]
  const std::size_t pad = std::min<std::size_t>(9, n - 1);
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) y.push_back(2 * x[0] - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) y.push_back(2 * x[n - 1] - x[n - 1 - i]);

  // forward pass, reverse, backward pass, reverse; each from the steady state of its first sample
  const auto [z1, z2] = unit_steady_state(section);
  run_section(section, y, z1 * y.front(), z2 * y.front());
  std::reverse(y.begin(), y.end());
  run_section(section, y, z1 * y.front(), z2 * y.front());
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + std::ptrdiff_t(pad), y.end() - std::ptrdiff_t(pad));
}

std::vector<double> butterworth_lowpass_zero_lag(const std::vector<double>& x,
                                                 double sampling_rate_hz, double cutoff_hz,
                                                 CutoffCorrection correction) {
  return filter_forward_backward(butterworth_lowpass_section(cutoff_hz, sampling_rate_hz, correction), x);
}

std::vector<double> butterworth_highpass_zero_lag(const std::vector<double>& x,
                                                  double sampling_rate_hz, double cutoff_hz,
                                                  CutoffCorrection correction) {
  return filter_forward_backward(butterworth_highpass_section(cutoff_hz, sampling_rate_hz, correction), x);
}

std::vector<double> butterworth_bandpass_zero_lag(const std::vector<double>& x,
                                                  double sampling_rate_hz, double low_hz,
                                                  double high_hz, CutoffCorrection correction) {
  if (!(low_hz < high_hz))
    throw std::invalid_argument("band-pass: low cut-off " + std::to_string(low_hz) +
                                " Hz must be below high cut-off " + std::to_string(high_hz) + " Hz");
  return butterworth_highpass_zero_lag(
      butterworth_lowpass_zero_lag(x, sampling_rate_hz, high_hz, correction), sampling_rate_hz,
      low_hz, correction);
}

}  // namespace kanegen::signal
