// where a simulation and its recording differ (runtime/fit/residuals.h), on residuals made to
// order: the score tree's shares in closed form; an impact oscillation found in its phase and band;
// white noise against a systematic residual; a residual that follows a state column, at its lag
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "kanegen/fit/residuals.h"

namespace kanegen::fit {
namespace {

constexpr double kPi = 3.14159265358979323846;

Component leaf(const std::string& name, const std::string& channel) {
  Component c;
  c.name = name;
  c.kind = Component::Kind::rms;
  c.channel = channel;
  return c;
}

Component group(const std::string& name, std::vector<Component> of, std::vector<double> w = {}) {
  Component c;
  c.name = name;
  c.kind = Component::Kind::rms_of;
  c.of = std::move(of);
  c.weights = std::move(w);
  return c;
}

// recorded 0 and simulated f(t) on 1 ms steps over [0, t_end]
std::pair<Series, Series> pair_of(double t_end, const std::function<double(double)>& f) {
  Series s, r;
  for (int i = 0; i * 1e-3 <= t_end + 1e-12; ++i) {
    const double t = i * 1e-3;
    s.t.push_back(t), r.t.push_back(t);
    s.v.push_back(f(t)), r.v.push_back(0.0);
  }
  return {s, r};
}

// a fixed pseudo-random sequence in [-1, 1]
double noise(std::uint32_t& state) {
  state = state * 1664525u + 1013904223u;
  return (state >> 8) / double(1u << 24) * 2 - 1;
}

TEST(Residuals, LeafSharesOfTheSquaredScore) {
  ScoreDefinition d;
  d.root = group("score", {leaf("a", "ch_a"), group("g", {leaf("b", "ch_b"), leaf("c", "ch_c")}, {3, 1})});
  ComponentValue v{"score", Component::Kind::rms_of, 0, {{"a", Component::Kind::rms, 3, {}},
                   {"g", Component::Kind::rms_of, 0, {{"b", Component::Kind::rms, 4, {}}, {"c", Component::Kind::rms, 2, {}}}}}};
  v.of[1].value = std::sqrt((3 * 16 + 4) / 4.0);  // 13
  const auto shares = leaf_shares(d, v);
  ASSERT_EQ(shares.size(), 3u);
  // score^2 = (9 + 13) / 2: a holds 9/22, g 13/22, split 48:4 between b and c
  EXPECT_NEAR(shares[0].share, 9.0 / 22, 1e-15);
  EXPECT_NEAR(shares[1].share, 13.0 / 22 * 48 / 52, 1e-15);
  EXPECT_NEAR(shares[2].share, 13.0 / 22 * 4 / 52, 1e-15);
  EXPECT_EQ(shares[1].path, "score/g/b");
  EXPECT_EQ(shares[1].channel, "ch_b");
}

// a 20 Hz oscillation in the first 50 ms of the GRF, a slow offset in the knee angle: each found in
// its own phase and band, and each channel's score share follows the tree
TEST(Residuals, ImpactOscillationInItsPhaseAndBand) {
  ScoreDefinition d;
  d.root = group("score", {leaf("grf", "grf"), leaf("knee", "knee")});
  Comparison c;
  c.channels["grf"] = pair_of(0.5, [](double t) { return t < 0.05 ? 100 * std::sin(2 * kPi * 20 * t) : 0.0; });
  c.channels["knee"] = pair_of(0.5, [](double t) { return 0.1 * std::sin(2 * kPi * 1.0 * t); });
  const Breakdown b = evaluate(d, c);
  ResidualOptions o;
  o.phases = {{"impact", 0.0, 0.05}, {"after", 0.05, 1.0}};
  const ResidualReport r = analyse_residuals(d, b, c, {}, o);
  double grf_impact_band = 0, grf_other_cells = 0, knee_fast = 0;
  for (const ResidualCell& cell : r.cells) {
    if (cell.channel == "grf" && cell.phase == "impact" && cell.band == "16-26 Hz") grf_impact_band = cell.channel_share;
    else if (cell.channel == "grf") grf_other_cells = std::max(grf_other_cells, cell.channel_share);
    if (cell.channel == "knee" && cell.band == "16-26 Hz") knee_fast += cell.channel_share;
    if (cell.channel == "grf" && cell.phase == "after") EXPECT_NEAR(cell.channel_share, 0.0, 1e-12);
  }
  // a 50 ms window resolves 20 Hz: the cycle's power spreads over 0-40 Hz, its largest part in 16-26
  EXPECT_GT(grf_impact_band, 0.35);
  EXPECT_GT(grf_impact_band, grf_other_cells);
  EXPECT_LT(knee_fast, 0.01);  // the slow offset: its trend within each phase is not "fast"
  const double grf_rms = b.root.of[0].value, knee_rms = b.root.of[1].value;
  EXPECT_NEAR(r.channels[0].score_share, grf_rms * grf_rms / (grf_rms * grf_rms + knee_rms * knee_rms), 1e-12);
  EXPECT_EQ(r.cells.front().channel, "grf");  // the larger share first
  double sum = 0;
  for (const ResidualCell& cell : r.cells) sum += cell.score_share;
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

TEST(Residuals, WhiteNoiseAgainstASystematicResidual) {
  ScoreDefinition d;
  d.root = group("score", {leaf("white", "white"), leaf("slow", "slow")});
  Comparison c;
  std::uint32_t state = 7;
  c.channels["white"] = pair_of(1.0, [&](double) { return noise(state); });
  c.channels["slow"] = pair_of(1.0, [](double t) { return std::sin(2 * kPi * 2 * t); });
  const ResidualReport r = analyse_residuals(d, evaluate(d, c), c, {}, {});
  EXPECT_LT(std::fabs(r.channels[1].lag1_autocorrelation), 0.1);  // "white" (channels in name order)
  EXPECT_LE(r.channels[1].decorrelation_s, 0.001 + 1e-12);
  EXPECT_GT(r.channels[0].lag1_autocorrelation, 0.99);
  // 1/e of a 2 Hz cosine autocorrelation: acos(1/e) / (2 pi 2) = 95 ms (finite-window bias aside)
  EXPECT_NEAR(r.channels[0].decorrelation_s, std::acos(std::exp(-1.0)) / (4 * kPi), 0.015);
}

// residual = 0.3 x (knee rate 10 ms earlier) + small noise: the knee rate is the first correlate,
// at +10 ms, well ahead of an unrelated column
TEST(Residuals, AResidualFollowingAStateColumn) {
  ScoreDefinition d;
  d.root = group("score", {leaf("grf", "grf")});
  auto rate = [](double t) { return std::sin(2 * kPi * 3 * t) + 0.5 * std::sin(2 * kPi * 7.3 * t); };
  std::uint32_t state = 3;
  Comparison c;
  c.channels["grf"] = pair_of(0.6, [&](double t) { return 0.3 * rate(t - 0.01) + 0.01 * noise(state); });
  std::map<std::string, Series> states;
  for (int i = 0; i <= 300; ++i) {  // on its own, coarser time base (2 ms)
    const double t = i * 2e-3;
    states["knee_rate"].t.push_back(t), states["knee_rate"].v.push_back(rate(t));
    states["unrelated"].t.push_back(t), states["unrelated"].v.push_back(std::cos(2 * kPi * 11 * t));
  }
  const ResidualReport r = analyse_residuals(d, evaluate(d, c), c, states, {});
  ASSERT_EQ(r.channels[0].correlates.size(), 2u);
  EXPECT_EQ(r.channels[0].correlates[0].column, "knee_rate");
  EXPECT_GT(r.channels[0].correlates[0].r, 0.99);
  EXPECT_NEAR(r.channels[0].correlates[0].lag_s, 0.01, 1e-9);
  EXPECT_LT(std::fabs(r.channels[0].correlates[1].r), 0.3);
}

TEST(Residuals, BadPhasesAndShortChannelsAreRefused) {
  ScoreDefinition d;
  d.root = group("score", {leaf("grf", "grf")});
  Comparison c;
  c.channels["grf"] = pair_of(0.1, [](double t) { return t; });
  ResidualOptions o;
  o.phases = {{"backwards", 0.05, 0.01}};
  EXPECT_THROW(analyse_residuals(d, evaluate(d, c), c, {}, o), std::invalid_argument);
  c.channels["grf"] = pair_of(0.004, [](double t) { return t; });
  EXPECT_THROW(analyse_residuals(d, evaluate(d, c), c, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace kanegen::fit
