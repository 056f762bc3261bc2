// Zero-lag Butterworth filters against the analytic magnitude of the bilinear-transformed
// 2nd-order Butterworth run twice: G(f) = 1 / (1 + (tan(pi f/fs) / K)^4) for low-pass and
// 1 / (1 + (K / tan(pi f/fs))^4) for high-pass, K = tan(pi fc/fs) / C or tan(pi fc/fs) C with
// Winter's C = (sqrt 2 - 1)^(1/4) = 0.802.
#include "kanegen/signal/butterworth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ks = kanegen::signal;

namespace {

const double pi = 3.14159265358979323846;
const double winter_c = std::pow(std::sqrt(2.0) - 1.0, 0.25);

double lowpass_zero_lag_gain(double f, double fs, double fc, bool corrected = true) {
  const double k = std::tan(pi * fc / fs) / (corrected ? winter_c : 1.0);
  return 1.0 / (1.0 + std::pow(std::tan(pi * f / fs) / k, 4));
}

double highpass_zero_lag_gain(double f, double fs, double fc, bool corrected = true) {
  const double k = std::tan(pi * fc / fs) * (corrected ? winter_c : 1.0);
  return 1.0 / (1.0 + std::pow(k / std::tan(pi * f / fs), 4));
}

// amplitude and phase of y ~ A sin(w t + phase) by least squares over its middle half
void measure(const std::vector<double>& y, double fs, double f, double& amplitude, double& phase) {
  const std::size_t n = y.size();
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (std::size_t i = n / 4; i < 3 * n / 4; ++i) {
    const double s = std::sin(2 * pi * f * double(i) / fs), c = std::cos(2 * pi * f * double(i) / fs);
    ss += s * s, sc += s * c, cc += c * c, ys += y[i] * s, yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a_sin = (ys * cc - yc * sc) / det, a_cos = (yc * ss - ys * sc) / det;
  amplitude = std::hypot(a_sin, a_cos);
  phase = std::atan2(a_cos, a_sin);
}

std::vector<double> sinusoid(std::size_t n, double fs, double f) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * pi * f * double(i) / fs);
  return x;
}

}  // namespace

TEST(Butterworth, WinterCorrectionFactor) {
  EXPECT_NEAR(ks::winter_cutoff_correction(2), 0.802, 5e-4);
  EXPECT_NEAR(ks::winter_cutoff_correction(2), winter_c, 1e-15);
  EXPECT_DOUBLE_EQ(ks::winter_cutoff_correction(1), 1.0);
}

// one pass squared (the forward-backward gain) equals the analytic formula at every frequency
TEST(Butterworth, SectionGainMatchesAnalyticMagnitude) {
  const double fs = 500;
  for (double fc : {2.0, 12.0, 23.0, 100.0}) {
    const ks::Biquad lp = ks::butterworth_lowpass_section(fc, fs);
    const ks::Biquad hp = ks::butterworth_highpass_section(fc, fs);
    const ks::Biquad lp_plain = ks::butterworth_lowpass_section(fc, fs, ks::CutoffCorrection::none);
    for (double f = 0.5; f < 250; f += 0.5) {
      EXPECT_NEAR(std::pow(ks::section_gain(lp, f, fs), 2), lowpass_zero_lag_gain(f, fs, fc), 1e-12);
      EXPECT_NEAR(std::pow(ks::section_gain(hp, f, fs), 2), highpass_zero_lag_gain(f, fs, fc), 1e-12);
      EXPECT_NEAR(std::pow(ks::section_gain(lp_plain, f, fs), 2),
                  lowpass_zero_lag_gain(f, fs, fc, false), 1e-12);
    }
    // corrected: the combined filter is -3 dB at fc; uncorrected: -6 dB
    EXPECT_NEAR(std::pow(ks::section_gain(lp, fc, fs), 2), 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(std::pow(ks::section_gain(hp, fc, fs), 2), 1 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(std::pow(ks::section_gain(lp_plain, fc, fs), 2), 0.5, 1e-12);
    EXPECT_NEAR(ks::section_gain(lp, 0, fs), 1.0, 1e-12);
  }
}

// filtering sinusoids: steady-state gain is the analytic G(f) and the phase is unchanged
TEST(Butterworth, ZeroLagLowpassOfSinusoidsHasAnalyticGainAndNoLag) {
  const double fs = 1000, fc = 12;
  for (double f : {2.0, 5.0, 10.0, 12.0, 15.0, 20.0, 40.0}) {
    const std::vector<double> y = ks::butterworth_lowpass_zero_lag(sinusoid(20000, fs, f), fs, fc);
    double amplitude = 0, phase = 0;
    measure(y, fs, f, amplitude, phase);
    EXPECT_NEAR(amplitude, lowpass_zero_lag_gain(f, fs, fc), 1e-6) << f << " Hz";
    if (amplitude > 1e-3) {
      EXPECT_NEAR(phase, 0.0, 1e-6) << f << " Hz";
    }
  }
}

TEST(Butterworth, ZeroLagHighpassAndBandpassOfSinusoids) {
  const double fs = 1000;
  for (double f : {2.0, 5.0, 9.0, 15.0, 23.0, 40.0, 100.0}) {
    const std::vector<double> x = sinusoid(20000, fs, f);
    double amplitude = 0, phase = 0;
    measure(ks::butterworth_highpass_zero_lag(x, fs, 9), fs, f, amplitude, phase);
    EXPECT_NEAR(amplitude, highpass_zero_lag_gain(f, fs, 9), 1e-6) << f << " Hz";
    // band-pass 9-23 Hz (thesis §7.5.4) = low-pass 23 Hz then high-pass 9 Hz
    measure(ks::butterworth_bandpass_zero_lag(x, fs, 9, 23), fs, f, amplitude, phase);
    EXPECT_NEAR(amplitude, lowpass_zero_lag_gain(f, fs, 23) * highpass_zero_lag_gain(f, fs, 9), 1e-6)
        << f << " Hz";
    if (amplitude > 1e-3) {
      EXPECT_NEAR(phase, 0.0, 1e-6) << f << " Hz";
    }
  }
}

// a constant passes a low-pass untouched (steady-state start), and a high-pass removes it
TEST(Butterworth, ConstantThroughLowpassAndHighpass) {
  const std::vector<double> x(300, 2.5);
  for (double v : ks::butterworth_lowpass_zero_lag(x, 500, 10)) EXPECT_NEAR(v, 2.5, 1e-12);
  for (double v : ks::butterworth_highpass_zero_lag(x, 500, 10)) EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(Butterworth, BadInputThrows) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(ks::butterworth_lowpass_zero_lag(x, 500, 250), std::invalid_argument);
  EXPECT_THROW(ks::butterworth_lowpass_zero_lag(x, 500, 0), std::invalid_argument);
  EXPECT_THROW(ks::butterworth_lowpass_zero_lag(x, -1, 10), std::invalid_argument);
  EXPECT_THROW(ks::butterworth_bandpass_zero_lag(x, 500, 23, 9), std::invalid_argument);
  EXPECT_THROW(ks::butterworth_lowpass_zero_lag({1.0, 2.0}, 500, 10), std::invalid_argument);
  EXPECT_THROW(ks::butterworth_lowpass_zero_lag({1.0, NAN, 2.0}, 500, 10), std::invalid_argument);
  EXPECT_NO_THROW(ks::butterworth_lowpass_zero_lag({1.0, 2.0, 3.0}, 500, 10));
}
