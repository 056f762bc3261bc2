// the least-squares polish (Eigen's Levenberg-Marquardt on a problem's residuals) on a curve fit
// with a known truth: it recovers the truth from a start far off, on 1 and 3 threads with the same
// result, within its budget, never ending worse than its start, and past failed evaluations
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "kanegen/fit/least_squares_polish.h"

namespace kanegen::fit {
namespace {

// y = a exp(-b t) + c sampled at 40 points of [0, 2] (truth a 2, b 3, c 0.5) and fitted in
// [0, 5] x [0.1, 10] x [-1, 1]; the score is the RMS of the misfit, as a match's. failures: a
// region (a > 4.5) where the "simulation" fails (score 1000, no residuals).
Problem curve_fit(std::atomic<long>& calls, bool failures = false) {
  Problem p;
  p.name = "curve fit";
  p.lower = {0, 0.1, -1};
  p.upper = {5, 10, 1};
  p.start = {4, 1, -0.5};
  p.least_squares = [&calls, failures](const std::vector<double>& x, std::vector<std::vector<double>>& blocks) {
    ++calls;
    blocks.clear();
    if (failures && x[0] > 4.5) return 1000.0;
    std::vector<double> r;
    double sum = 0;
    for (int i = 0; i < 40; ++i) {
      const double t = 2.0 * i / 39;
      const double d = (x[0] * std::exp(-x[1] * t) + x[2]) - (2 * std::exp(-3 * t) + 0.5);
      r.push_back(d / std::sqrt(40.0));
      sum += d * d / 40;
    }
    blocks.push_back(r);
    return std::sqrt(sum);
  };
  p.fitness = [p](const std::vector<double>& x) {
    std::vector<std::vector<double>> b;
    return p.least_squares(x, b);
  };
  return p;
}

TEST(LeastSquaresPolish, RecoversACurveFitsTruthOnAnyThreads) {
  std::vector<PolishResult> runs;
  for (const unsigned threads : {1u, 3u}) {
    std::atomic<long> calls{0};
    const Problem p = curve_fit(calls);
    long steps = 0;
    runs.push_back(polish_least_squares(p, p.start, 400, 0, threads, [&](long, double, const std::vector<double>&) { ++steps; }));
    const PolishResult& r = runs.back();
    EXPECT_NEAR(r.best_x[0], 2.0, 1e-6);
    EXPECT_NEAR(r.best_x[1], 3.0, 1e-6);
    EXPECT_NEAR(r.best_x[2], 0.5, 1e-6);
    EXPECT_LT(r.best, 1e-7);
    EXPECT_EQ(r.evaluations, calls.load());  // every simulation counted, none repeated
    EXPECT_LE(r.evaluations, 400);
    EXPECT_GT(steps, 2);
  }
  EXPECT_EQ(runs[0].best_x, runs[1].best_x);
  EXPECT_EQ(runs[0].best, runs[1].best);
  EXPECT_EQ(runs[0].evaluations, runs[1].evaluations);
}

TEST(LeastSquaresPolish, StaysWithinItsBudgetAndStopsAtTheTarget) {
  std::atomic<long> calls{0};
  const Problem p = curve_fit(calls);
  std::vector<std::vector<double>> b;
  const double f0 = p.least_squares(p.start, b);
  calls = 0;
  const PolishResult few = polish_least_squares(p, p.start, 12, 0, 2);
  EXPECT_LE(few.evaluations, 12);
  EXPECT_EQ(few.evaluations, calls.load());
  EXPECT_LE(few.best, f0);
  const PolishResult to_target = polish_least_squares(p, p.start, 400, 0.05, 2);
  EXPECT_LE(to_target.best, 0.05);
  const PolishResult whole = polish_least_squares(p, p.start, 400, 0, 2);
  EXPECT_LT(to_target.evaluations, whole.evaluations);
  // from the minimum itself nothing is gained, and the start comes back exactly
  const std::vector<double> truth = {2, 3, 0.5};
  const PolishResult there = polish_least_squares(p, truth, 100, 0, 2);
  EXPECT_EQ(there.best_x, truth);
  EXPECT_EQ(there.best, 0.0);
}

// steps into the failing region are scored as failures, and the polish goes on around them; from a
// failing start there is nothing to linearise and the start is returned
TEST(LeastSquaresPolish, GoesPastFailedSimulations) {
  std::atomic<long> calls{0};
  const Problem p = curve_fit(calls, true);
  const PolishResult r = polish_least_squares(p, {4.4, 0.3, 0.9}, 600, 0, 2);
  EXPECT_NEAR(r.best_x[0], 2.0, 1e-5);
  EXPECT_LT(r.best, 1e-6);
  const PolishResult stuck = polish_least_squares(p, {4.8, 1, 0}, 600, 0, 2);
  EXPECT_EQ(stuck.best, 1000.0);
  EXPECT_EQ(stuck.evaluations, 1);
}

}  // namespace
}  // namespace kanegen::fit
