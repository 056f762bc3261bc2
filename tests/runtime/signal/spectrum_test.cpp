// Known answers for the spectral chain of thesis §4.3.2 (eqs 4.1-4.3).
#include "kanegen/signal/spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>
#include <vector>

namespace ks = kanegen::signal;

namespace {

const double pi = 3.14159265358979323846;

std::vector<double> sinusoid(std::size_t n, double fs, double frequency_hz, double amplitude,
                             double phase = 0.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = amplitude * std::sin(2 * pi * frequency_hz * double(i) / fs + phase);
  return x;
}

std::vector<double> white_noise(std::size_t n, double sigma, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = normal(generator);
  return x;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

// a sinusoid on bin k of an unpadded window: peak at bin k with the sinusoid's amplitude,
// P = a^2, S = a^2 / df, nothing elsewhere
TEST(Spectrum, SinusoidOnBinCentreHasItsAmplitudeAtItsBin) {
  const double fs = 1000, a = 3;
  const ks::Spectrum s = ks::power_spectrum(sinusoid(500, fs, 20, a, 0.3), fs);
  ASSERT_EQ(s.frequency_hz.size(), 251u);
  EXPECT_DOUBLE_EQ(s.frequency_step_hz, 2.0);
  std::size_t peak = 0;
  for (std::size_t k = 0; k < s.amplitude.size(); ++k)
    if (s.amplitude[k] > s.amplitude[peak]) peak = k;
  EXPECT_EQ(peak, 10u);
  EXPECT_DOUBLE_EQ(s.frequency_hz[peak], 20.0);
  EXPECT_NEAR(s.amplitude[10], a, 1e-12);
  EXPECT_NEAR(s.power[10], a * a, 1e-11);
  EXPECT_NEAR(s.psd[10], a * a / 2.0, 1e-11);
  for (std::size_t k = 0; k < s.amplitude.size(); ++k)
    if (k != 10) {
      EXPECT_LT(s.amplitude[k], 1e-12) << "bin " << k;
    }
}

// padding M = 5N: the amplitude drops by N/M, eq 4.1 gives P = a^2 N/M (the sinusoid's power
// now spreads over five times as many bins) and the PSD at 20 Hz is unchanged, a^2 / (fs/N)
TEST(Spectrum, PaddedSinusoidKeepsItsPsd) {
  const double fs = 1000, a = 3;
  const ks::Spectrum s = ks::power_spectrum(sinusoid(500, fs, 20, a), fs, 2500);
  EXPECT_DOUBLE_EQ(s.frequency_step_hz, 0.4);
  EXPECT_NEAR(s.frequency_hz[50], 20.0, 1e-12);
  EXPECT_NEAR(s.amplitude[50], a / 5, 1e-12);
  EXPECT_NEAR(s.power[50], a * a / 5, 1e-11);
  EXPECT_NEAR(s.psd[50], a * a / 2.0, 1e-10);
}

// amplitudes 2 and 1 in one 0.1 s window padded to 0.5 s: PSD ratio 4 at their bins
TEST(Spectrum, AmplitudeRatioTwoGivesPsdRatioFour) {
  const double fs = 1000;
  std::vector<double> x = sinusoid(100, fs, 20, 2.0, 0.4);
  const std::vector<double> y = sinusoid(100, fs, 50, 1.0, 1.1);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
  const ks::Spectrum s = ks::power_spectrum(x, fs, 500);
  ASSERT_DOUBLE_EQ(s.frequency_hz[10], 20.0);
  ASSERT_DOUBLE_EQ(s.frequency_hz[25], 50.0);
  EXPECT_NEAR(s.psd[10] / s.psd[25], 4.0, 1e-9);
  EXPECT_NEAR(s.amplitude[10] / s.amplitude[25], 2.0, 1e-10);

  // the same two amplitudes as separate signals at one frequency
  const ks::Spectrum s2 = ks::power_spectrum(sinusoid(100, fs, 30, 2.0), fs, 500);
  const ks::Spectrum s1 = ks::power_spectrum(sinusoid(100, fs, 30, 1.0), fs, 500);
  for (std::size_t k = 0; k < s1.psd.size(); ++k)
    if (s1.psd[k] > 1e-20) {
      EXPECT_NEAR(s2.psd[k] / s1.psd[k], 4.0, 1e-9) << "bin " << k;
    }
}

// eq 4.1: the same window padded to any length keeps the total power over the bins. With no
// power at DC and at Nyquist (sum x = 0 and sum (-1)^n x_n = 0, neither changes with padding)
// Parseval gives sum_k P_k = 2/N sum_n x_n^2 exactly.
TEST(Spectrum, PaddingKeepsTotalPower) {
  const double fs = 1000;
  const std::size_t n = 100;
  std::vector<double> x = white_noise(n, 1.0, 7);
  // project out the constant and the alternating sequence (orthogonal for even N)
  double mean = sum(x) / double(n), alternating = 0;
  for (std::size_t i = 0; i < n; ++i) x[i] -= mean;
  for (std::size_t i = 0; i < n; ++i) alternating += (i % 2 ? -1.0 : 1.0) * x[i];
  for (std::size_t i = 0; i < n; ++i) x[i] -= (i % 2 ? -1.0 : 1.0) * alternating / double(n);
  double energy = 0;
  for (double v : x) energy += v * v;
  const double expected = 2.0 * energy / double(n);

  for (std::size_t m : {100u, 128u, 250u, 500u, 501u, 1000u, 1023u}) {
    const ks::Spectrum s = ks::power_spectrum(x, fs, m);
    EXPECT_NEAR(sum(s.power), expected, 1e-12 * expected) << "padded to " << m;
    // without the (N+L)/N correction the total would fall as N/(N+L)
    double uncorrected = 0;
    for (double a : s.amplitude) uncorrected += a * a;
    EXPECT_NEAR(uncorrected, expected * double(n) / double(m), 1e-12 * expected) << "padded to " << m;
  }

  // the PSD at a common frequency does not depend on the padding either
  const ks::Spectrum s500 = ks::power_spectrum(x, fs, 500), s1000 = ks::power_spectrum(x, fs, 1000);
  for (std::size_t k = 0; k < s500.psd.size(); ++k)
    EXPECT_NEAR(s1000.psd[2 * k], s500.psd[k], 1e-12 * (1 + s500.psd[k])) << "bin " << k;
}

// eq 4.3: a copy scaled by 0.5 is 10 log10(0.25) = -6.0206 dB at every frequency, through the
// whole chain (window, detrend, pad)
TEST(Spectrum, HalfScaledCopyIsMinus6dB) {
  const double fs = 1000;
  const std::vector<double> x = white_noise(400, 1.0, 11);
  std::vector<double> y = x;
  for (double& v : y) v *= 0.5;
  const ks::SpectralWindow options;  // 0.1 s window, padded to 0.5 s, least-squares detrend
  const ks::Spectrum sx = ks::window_power_spectrum(x, fs, 37, options);
  const ks::Spectrum sy = ks::window_power_spectrum(y, fs, 37, options);
  EXPECT_EQ(sx.signal_samples, 100u);
  EXPECT_EQ(sx.padded_samples, 500u);
  const std::vector<double> t = ks::transfer_function_db(sy, sx);
  const double expected = 10 * std::log10(0.25);
  EXPECT_NEAR(expected, -6.0206, 1e-4);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (sx.psd[k] == 0) continue;  // DC can be exactly zero after mean removal: 0/0
    EXPECT_NEAR(t[k], expected, 1e-10) << "bin " << k;
    ++checked;
  }
  EXPECT_GE(checked, t.size() - 1);
  for (const ks::Band& band : ks::thesis_bands()) {
    EXPECT_NEAR(ks::band_transfer_db(sy, sx, band), expected, 1e-10);
    EXPECT_NEAR(ks::mean_band_transfer_db(sy, sx, band), expected, 1e-10);
  }
}

// a signal and its copy through a known linear filter: circular filtering makes Y_k = H(f_k) X_k
// exact, so the transfer function is the filter's gain 20 log10|H| at every bin
TEST(Spectrum, TransferFunctionOfCircularFilterIsItsGain) {
  const double fs = 1000;
  const std::size_t n = 1000;
  const std::vector<double> x = white_noise(n, 1.0, 3);
  // y_n = 0.5 x_n + 0.3 x_{n-1} + 0.2 x_{n-2} (indices mod N)
  const double h[3] = {0.5, 0.3, 0.2};
  std::vector<double> y(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < 3; ++j) y[i] += h[j] * x[(i + n - j) % n];
  const ks::Spectrum sx = ks::power_spectrum(x, fs), sy = ks::power_spectrum(y, fs);
  const std::vector<double> t = ks::transfer_function_db(sy, sx);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double w = 2 * pi * sx.frequency_hz[k] / fs;
    const std::complex<double> gain = h[0] + h[1] * std::polar(1.0, -w) + h[2] * std::polar(1.0, -2 * w);
    EXPECT_NEAR(t[k], 20 * std::log10(std::abs(gain)), 1e-8) << sx.frequency_hz[k] << " Hz";
  }
}

// the realistic case: white noise through a first-order recursive low-pass (fc 50 Hz), 120
// windows of 0.1 s, least-squares detrended, padded to 0.5 s and ensemble-averaged. The estimate
// is the gain smoothed by the window's 10 Hz-wide spectral kernel, plus edge effects (the
// filter's memory of samples before the window, detrending); this bias does not shrink with more
// windows. Tolerance: 0.5 dB from 10 to 100 Hz (at and above the window's resolution 1/0.1 s),
// 1 dB from 2 to 8 Hz (below it; measured 0.47 dB at 2 Hz). End-point detrending fails this on
// white noise (9 dB off at 2 Hz: the line through two noisy end samples is a random ramp), see
// docs/spectral.md.
TEST(Spectrum, EnsembleTransferFunctionOfRecursiveFilterIsItsGain) {
  const double fs = 1000;
  const double alpha = std::exp(-2 * pi * 50 / fs);
  const std::vector<double> x = white_noise(20000, 1.0, 5);  // 20 s
  std::vector<double> y(x.size());
  double state = 0;
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = state = alpha * state + (1 - alpha) * x[i];

  std::vector<ks::Spectrum> px, py;
  for (std::size_t start = 1000; start + 100 <= x.size() && px.size() < 120; start += 150) {
    px.push_back(ks::window_power_spectrum(x, fs, start));
    py.push_back(ks::window_power_spectrum(y, fs, start));
  }
  ASSERT_EQ(px.size(), 120u);
  const ks::Spectrum sx = ks::ensemble_average(px), sy = ks::ensemble_average(py);
  const std::vector<double> t = ks::transfer_function_db(sy, sx);
  double worst = 0, worst_below_resolution = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double f = sx.frequency_hz[k];
    if (f < 2 || f > 100) continue;
    const double w = 2 * pi * f / fs;
    const double gain = (1 - alpha) / std::abs(1.0 - alpha * std::polar(1.0, -w));
    double& target = f < 10 ? worst_below_resolution : worst;
    target = std::max(target, std::abs(t[k] - 20 * std::log10(gain)));
  }
  EXPECT_LT(worst, 0.5);
  EXPECT_LT(worst_below_resolution, 1.0);
  RecordProperty("worst_error_below_10hz_db", std::to_string(worst_below_resolution));
  RecordProperty("worst_error_db", std::to_string(worst));
}

TEST(Spectrum, EnsembleAverageIsMeanPowerAndRmsAmplitude) {
  const double fs = 1000;
  const ks::Spectrum a = ks::power_spectrum(sinusoid(500, fs, 20, 1.0), fs);
  const ks::Spectrum b = ks::power_spectrum(sinusoid(500, fs, 20, 3.0), fs);
  const ks::Spectrum mean = ks::ensemble_average({a, b});
  EXPECT_NEAR(mean.power[10], 5.0, 1e-11);
  EXPECT_NEAR(mean.psd[10], 2.5, 1e-11);
  EXPECT_NEAR(mean.amplitude[10], std::sqrt(5.0), 1e-12);
  EXPECT_EQ(mean.signal_samples, 500u);
  const ks::Spectrum other = ks::power_spectrum(sinusoid(500, fs, 20, 1.0), fs, 1000);
  EXPECT_THROW(ks::ensemble_average({a, other}), std::invalid_argument);
  EXPECT_THROW(ks::ensemble_average({}), std::invalid_argument);
  EXPECT_THROW(ks::transfer_function_db(a, other), std::invalid_argument);
}

TEST(Spectrum, DetrendingGivesZeroMeanAndEqualEnds) {
  std::vector<double> x = white_noise(50, 1.0, 9);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 3.0 + 0.2 * double(i);
  const std::vector<double> e = ks::remove_mean_and_trend(x, ks::Detrend::end_points);
  EXPECT_NEAR(sum(e), 0.0, 1e-12);
  EXPECT_NEAR(e.front(), e.back(), 1e-12);
  const std::vector<double> l = ks::remove_mean_and_trend(x, ks::Detrend::least_squares);
  EXPECT_NEAR(sum(l), 0.0, 1e-12);
  double slope = 0;  // a least-squares residual is orthogonal to (i - mean i)
  for (std::size_t i = 0; i < l.size(); ++i) slope += (double(i) - 24.5) * l[i];
  EXPECT_NEAR(slope, 0.0, 1e-10);
  // a straight line goes entirely
  std::vector<double> line(20);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = 1.5 - 0.25 * double(i);
  for (ks::Detrend d : {ks::Detrend::end_points, ks::Detrend::least_squares})
    for (double v : ks::remove_mean_and_trend(line, d)) EXPECT_NEAR(v, 0.0, 1e-12);
  EXPECT_NEAR(sum(ks::remove_mean_and_trend(line, ks::Detrend::mean)), 0.0, 1e-12);
  EXPECT_EQ(ks::remove_mean_and_trend(line, ks::Detrend::none), line);
}

// two sinusoids on bins: 10 Hz amplitude 1 and 20 Hz amplitude 0.5, unpadded, df = 2 Hz
TEST(Spectrum, BandSummaryOfTwoSinusoids) {
  const double fs = 1000;
  std::vector<double> x = sinusoid(500, fs, 10, 1.0);
  const std::vector<double> y = sinusoid(500, fs, 20, 0.5);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
  const ks::Spectrum s = ks::power_spectrum(x, fs);
  const ks::BandSummary low = ks::band_summary(s, {2, 14});
  EXPECT_EQ(low.bins, 7u);  // 2, 4, ..., 14 Hz
  EXPECT_NEAR(low.power, 1.0, 1e-11);
  EXPECT_NEAR(low.mean_psd, 0.5 / 7, 1e-11);
  EXPECT_NEAR(low.peak_psd, 0.5, 1e-11);
  EXPECT_DOUBLE_EQ(low.peak_frequency_hz, 10.0);
  const ks::BandSummary high = ks::band_summary(s, {16, 26});
  EXPECT_EQ(high.bins, 6u);
  EXPECT_NEAR(high.power, 0.25, 1e-11);
  EXPECT_DOUBLE_EQ(high.peak_frequency_hz, 20.0);
  EXPECT_THROW(ks::band_summary(s, {600, 700}), std::invalid_argument);
  EXPECT_THROW(ks::band_summary(s, {14, 2}), std::invalid_argument);
}

TEST(Spectrum, ParseBands) {
  const std::vector<ks::Band> b = ks::parse_bands("2-14,16-26");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].low_hz, 2);
  EXPECT_EQ(b[0].high_hz, 14);
  EXPECT_EQ(b[1].low_hz, 16);
  EXPECT_EQ(b[1].high_hz, 26);
  const std::vector<ks::Band> c = ks::parse_bands(" 9.5 - 23.25 ");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].low_hz, 9.5);
  EXPECT_EQ(c[0].high_hz, 23.25);
  for (const char* bad : {"", "2", "2-", "-14", "a-b", "14-2", "2-14,", "2-14x", "-1-3"})
    EXPECT_THROW(ks::parse_bands(bad), std::invalid_argument) << "'" << bad << "'";
}

// cumulative power (thesis §7.3.1): powers 1 at 10 Hz and 0.04 at 40 Hz, 96.2 % below 10 Hz
TEST(Spectrum, CumulativePowerCutoffs) {
  const double fs = 1000;
  std::vector<double> x = sinusoid(500, fs, 10, 1.0);
  const std::vector<double> y = sinusoid(500, fs, 40, 0.2);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
  const ks::Spectrum s = ks::power_spectrum(x, fs);
  EXPECT_DOUBLE_EQ(ks::cumulative_power_cutoff_hz(s, 0.95), 10.0);
  EXPECT_DOUBLE_EQ(ks::cumulative_power_cutoff_hz(s, 0.99), 40.0);
  EXPECT_DOUBLE_EQ(ks::cumulative_power_cutoff_hz(s, 1.0), 40.0);
  EXPECT_THROW(ks::cumulative_power_cutoff_hz(s, 0.0), std::invalid_argument);
  EXPECT_THROW(ks::cumulative_power_cutoff_hz(s, 1.5), std::invalid_argument);
  EXPECT_THROW(ks::cumulative_power_cutoff_hz(ks::power_spectrum(std::vector<double>(10, 0.0), fs), 0.95),
               std::invalid_argument);
}

TEST(Spectrum, BadInputThrows) {
  const double fs = 1000;
  EXPECT_THROW(ks::power_spectrum({1.0}, fs), std::invalid_argument);
  EXPECT_THROW(ks::power_spectrum({1.0, 2.0, 3.0}, fs, 2), std::invalid_argument);
  EXPECT_THROW(ks::power_spectrum({1.0, 2.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(ks::power_spectrum({1.0, NAN}, fs), std::invalid_argument);
  EXPECT_THROW(ks::remove_mean_and_trend({1.0}), std::invalid_argument);
  const std::vector<double> x(150, 1.0);
  EXPECT_THROW(ks::window_power_spectrum(x, fs, 60), std::invalid_argument);  // 100 samples from 60
  EXPECT_NO_THROW(ks::window_power_spectrum(x, fs, 50));
  EXPECT_THROW(ks::window_power_spectrum(x, fs, 0, {0.1, 0.05}), std::invalid_argument);
  EXPECT_THROW(ks::samples_in(0.001, fs), std::invalid_argument);
}
