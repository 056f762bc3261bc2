// Winter's residual analysis on a known signal plus white noise of known level, against the
// residual expected in closed form: for white noise of rms sigma the residual after a zero-lag
// low-pass of gain G(f) is sigma^2 (2/fs) int_0^{fs/2} (1 - G)^2 df, and a sinusoid of amplitude
// a at f_j leaves (a^2/2)(1 - G(f_j))^2.
#include "kanegen/signal/cutoff_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

namespace ks = kanegen::signal;

namespace {

const double pi = 3.14159265358979323846;

double lowpass_zero_lag_gain(double f, double fs, double fc) {
  const double k = std::tan(pi * fc / fs) / std::pow(std::sqrt(2.0) - 1.0, 0.25);
  return 1.0 / (1.0 + std::pow(std::tan(pi * f / fs) / k, 4));
}

struct Component {
  double frequency_hz, amplitude;
};

// expected residual rms of sinusoids + white noise (sigma) low-passed at fc
double expected_residual(const std::vector<Component>& signal, double sigma, double fs, double fc) {
  double r2 = 0;
  for (const Component& c : signal)
    r2 += 0.5 * c.amplitude * c.amplitude * std::pow(1 - lowpass_zero_lag_gain(c.frequency_hz, fs, fc), 2);
  const int steps = 20000;
  double integral = 0;
  for (int i = 0; i < steps; ++i) {
    const double f = (i + 0.5) * (0.5 * fs) / steps;
    integral += std::pow(1 - lowpass_zero_lag_gain(f, fs, fc), 2);
  }
  r2 += sigma * sigma * integral / steps;
  return std::sqrt(r2);
}

}  // namespace

TEST(ResidualAnalysisWinter, SignalPlusWhiteNoiseOfKnownLevel) {
  const double fs = 1000, sigma = 0.05;
  const std::vector<Component> signal = {{2.0, 1.0}, {5.0, 0.5}};
  const std::size_t n = 20000;
  std::mt19937 generator(21);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (const Component& c : signal) x[i] += c.amplitude * std::sin(2 * pi * c.frequency_hz * double(i) / fs);
    x[i] += normal(generator);
  }

  ks::ResidualAnalysisOptions options;
  options.min_cutoff_hz = 1;
  options.max_cutoff_hz = 250;
  options.step_hz = 1;
  const ks::ResidualAnalysis r = ks::residual_analysis_winter(x, fs, options);
  ASSERT_EQ(r.cutoff_hz.size(), 250u);
  EXPECT_DOUBLE_EQ(r.tail_start_hz, 125.5);

  // the same analysis on the expected residual curve
  std::vector<double> expected(r.cutoff_hz.size());
  double m = 0, sf = 0, sr = 0, sff = 0, sfr = 0;
  for (std::size_t i = 0; i < r.cutoff_hz.size(); ++i) {
    expected[i] = expected_residual(signal, sigma, fs, r.cutoff_hz[i]);
    if (r.cutoff_hz[i] < r.tail_start_hz) continue;
    m += 1, sf += r.cutoff_hz[i], sr += expected[i], sff += r.cutoff_hz[i] * r.cutoff_hz[i],
        sfr += r.cutoff_hz[i] * expected[i];
  }
  const double slope = (m * sfr - sf * sr) / (m * sff - sf * sf);
  const double intercept = (sr - slope * sf) / m;
  // expected cut-off where the expected residual meets the intercept, and the cut-offs where it
  // is two standard errors of an rms from N samples (a / sqrt(2N)) above or below it: within
  // that range the sample residual cannot tell the crossing apart
  auto crossing = [&](double level) {
    for (std::size_t i = 1; i < expected.size(); ++i)
      if (expected[i] <= level)
        return r.cutoff_hz[i - 1] + (expected[i - 1] - level) / (expected[i - 1] - expected[i]);
    return r.cutoff_hz.back();
  };
  const double standard_error = intercept / std::sqrt(2.0 * double(n));
  const double expected_cutoff = crossing(intercept);
  const double earliest = crossing(intercept + 2 * standard_error);
  const double latest = crossing(intercept - 2 * standard_error);

  // the residual curve follows the closed form (noise rms estimated from 2 10^4 samples: 0.5 %)
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(r.residual_rms[i], expected[i], 0.03 * expected[i]) << r.cutoff_hz[i] << " Hz";
  // the intercept estimates the noise level
  EXPECT_NEAR(intercept, sigma, 0.05 * sigma);
  EXPECT_NEAR(r.noise_intercept, intercept, 0.03 * sigma);
  EXPECT_LT(r.noise_slope, 0);
  // cut-off where residual = intercept: above the 5 Hz component, close to the expected one
  EXPECT_GT(r.selected_cutoff_hz, 5.0);
  EXPECT_GE(r.selected_cutoff_hz, earliest);
  EXPECT_LE(r.selected_cutoff_hz, latest);
  std::printf("residual analysis: intercept %.5f (sigma %.5f, expected %.5f), cut-off %.2f Hz "
              "(expected %.2f, range %.2f-%.2f)\n",
              r.noise_intercept, sigma, intercept, r.selected_cutoff_hz, expected_cutoff, earliest, latest);
  RecordProperty("selected_cutoff_hz", std::to_string(r.selected_cutoff_hz));
  RecordProperty("expected_cutoff_hz", std::to_string(expected_cutoff));
}

TEST(ResidualAnalysisWinter, BadOptionsThrow) {
  const std::vector<double> x(200, 1.0);
  ks::ResidualAnalysisOptions options;
  options.max_cutoff_hz = 600;
  EXPECT_THROW(ks::residual_analysis_winter(x, 1000, options), std::invalid_argument);
  options.max_cutoff_hz = 100;
  options.step_hz = 0;
  EXPECT_THROW(ks::residual_analysis_winter(x, 1000, options), std::invalid_argument);
  options.step_hz = 1;
  options.tail_start_hz = 100;  // a single cut-off in the tail
  EXPECT_THROW(ks::residual_analysis_winter(x, 1000, options), std::invalid_argument);
  EXPECT_THROW(ks::residual_analysis_winter(x, 0, {}), std::invalid_argument);
}
