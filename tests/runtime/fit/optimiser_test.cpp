// the lockstep island optimiser (runtime/fit/optimiser.h) on closed-form problems: every algorithm
// finds the minimum of a shifted sphere; two runs with the same seed and islands give the same
// result; a run stopped and resumed from its checkpoint ends where the uninterrupted run does; the
// first populations about the start point and CMA-ES's first step follow their settings
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <atomic>
#include <map>
#include <mutex>

#include "kanegen/fit/optimiser.h"

namespace kanegen::fit {
namespace {

// sum (x_i - 0.3 i)^2 over 5 dimensions in [-2, 2]: minimum 0 at x_i = 0.3 i
Problem sphere(const std::string& name) {
  Problem p;
  p.name = name;
  p.lower.assign(5, -2.0);
  p.upper.assign(5, 2.0);
  p.start.assign(5, 1.5);
  p.fitness = [](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - 0.3 * i) * (x[i] - 0.3 * i);
    return s;
  };
  return p;
}

OptimiserSpec spec(const std::string& algorithm, long budget) {
  OptimiserSpec o;
  o.algorithm = algorithm;
  o.population = 12;
  o.islands = 2;
  o.budget = budget;
  o.seed = 3;
  return o;
}

TEST(Optimiser, EveryAlgorithmFindsTheSphereMinimum) {
  auto runner = thread_runner();
  // pso_gen keeps its velocities only within an evolve call's generations (10 per round here), and
  // the ring migration moves particles under its memory: it converges slower than on one island;
  // simulated annealing re-anneals from T = 10 every round (temperatures for scores in %)
  const std::map<std::string, double> tolerance = {{"cmaes", 1e-6}, {"sga", 0.05}, {"sade", 1e-6}, {"de1220", 1e-6},
                                                   {"pso_gen", 1e-2}, {"simulated_annealing", 0.05}};
  for (const auto& [a, tol] : tolerance) {
    OptimiserSpec o = spec(a, 6000);
    if (a == "pso_gen") o.generations_per_round = 10;
    const OptimiserResult r = optimise(sphere("sphere " + a), o, "", false, *runner, nullptr);
    std::printf("%-20s best %.3e after %ld evaluations, %u rounds\n", a.c_str(), r.best, r.evaluations, r.rounds);
    EXPECT_LT(r.best, tol) << a;
    EXPECT_GE(r.evaluations, 6000) << a;
  }
}

TEST(Optimiser, SameSeedSameResult) {
  auto runner = thread_runner();
  const OptimiserResult a = optimise(sphere("sphere same"), spec("cmaes", 1000), "", false, *runner, nullptr);
  const OptimiserResult b = optimise(sphere("sphere same"), spec("cmaes", 1000), "", false, *runner, nullptr);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(Optimiser, ResumedRunEndsWhereTheUninterruptedOneDoes) {
  auto runner = thread_runner();
  const std::string ck = (std::filesystem::temp_directory_path() / "kanegen_optimiser_test.ckpt").string();
  std::filesystem::remove(ck);
  const OptimiserResult whole = optimise(sphere("sphere resume"), spec("sade", 1200), "", false, *runner, nullptr);
  optimise(sphere("sphere resume"), spec("sade", 500), ck, false, *runner, nullptr);  // stops at ~500
  const OptimiserResult resumed = optimise(sphere("sphere resume"), spec("sade", 1200), ck, true, *runner, nullptr);
  EXPECT_EQ(resumed.best, whole.best);
  EXPECT_EQ(resumed.best_x, whole.best_x);
  EXPECT_EQ(resumed.evaluations, whole.evaluations);
  EXPECT_EQ(resumed.rounds, whole.rounds);
  std::filesystem::remove(ck);
}

// the points a run evaluates, in the order they came
struct Recorder {
  std::mutex mutex;
  std::vector<std::vector<double>> points;
  Problem wrap(Problem p) {
    auto f = p.fitness;
    p.fitness = [this, f](const std::vector<double>& x) {
      std::lock_guard<std::mutex> lock(mutex);
      points.push_back(x);
      return f(x);
    };
    return p;
  }
};

// the root mean square distance from `c` per coordinate, over the points [from, to)
double rms_spread(const std::vector<std::vector<double>>& pts, std::size_t from, std::size_t to, const std::vector<double>& c) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i)
    for (std::size_t k = 0; k < c.size(); ++k) s += (pts[i][k] - c[k]) * (pts[i][k] - c[k]);
  return std::sqrt(s / ((to - from) * c.size()));
}

// around_start: the first populations are normal about the start with start_spread x range (4 here)
// as standard deviation, clipped to the bounds; uniform ones spread over the whole box
TEST(Optimiser, FirstPopulationsAboutTheStart) {
  auto runner = thread_runner();
  for (const double spread : {0.02, 0.05}) {
    Recorder rec;
    OptimiserSpec o = spec("cmaes", 1);
    o.population = 40;
    o.first_population = "around_start";
    o.start_spread = spread;
    Problem p = rec.wrap(sphere("sphere around " + std::to_string(spread)));
    p.start = {0.1, -0.4, 0.5, 0.0, 0.2};
    optimise(p, o, "", false, *runner, nullptr);
    ASSERT_GE(rec.points.size(), 80u);
    for (std::size_t i = 0; i < 80; ++i)
      for (std::size_t k = 0; k < 5; ++k) EXPECT_LE(std::fabs(rec.points[i][k] - p.start[k]), 6 * spread * 4) << i;
    // 79 draws x 5 coordinates (one individual is the start itself): the spread within 20 %
    EXPECT_NEAR(rms_spread(rec.points, 0, 80, p.start) / std::sqrt(79.0 / 80.0), spread * 4, 0.2 * spread * 4);
  }
  Recorder rec;
  OptimiserSpec o = spec("cmaes", 1);
  o.population = 40;
  Problem p = rec.wrap(sphere("sphere uniform"));
  optimise(p, o, "", false, *runner, nullptr);
  // uniform in [-2, 2]: 4 / sqrt(12) = 1.155 about the centre
  EXPECT_NEAR(rms_spread(rec.points, 0, 80, std::vector<double>(5, 0.0)), 1.155, 0.15);
}

// CMA-ES's first generation is drawn about its mean (the best of the first population) with
// sigma0 x range as standard deviation
TEST(Optimiser, CmaesFirstStepIsSigma0OfTheRange) {
  auto runner = thread_runner();
  for (const double sigma0 : {0.01, 0.05}) {
    Recorder rec;
    OptimiserSpec o = spec("cmaes", 2 * 40 + 1);
    o.population = 40;
    o.islands = 1;
    o.sigma0 = sigma0;
    Problem p = rec.wrap(sphere("sphere sigma " + std::to_string(sigma0)));
    optimise(p, o, "", false, *runner, nullptr);
    ASSERT_GE(rec.points.size(), 80u);
    const auto f = sphere("").fitness;
    std::size_t best = 0;
    for (std::size_t i = 0; i < 40; ++i)
      if (f(rec.points[i]) < f(rec.points[best])) best = i;
    const std::vector<double> mean = rec.points[best];
    EXPECT_NEAR(rms_spread(rec.points, 40, 80, mean), sigma0 * 4, 0.2 * sigma0 * 4) << sigma0;
  }
}

// one island on 1, 2 and 3 threads: cmaes simulates each generation in parallel, sade in turn; the
// run is the same bit for bit, and each point is simulated once (counted by the problem itself).
// The coarse score (steps of 0.05) stalls the islands, so that restarts, simulated in parallel
// too, happen.
TEST(Optimiser, ThreadsDoNotChangeTheRun) {
  for (const std::string algorithm : {"cmaes", "sade"}) {
    std::vector<OptimiserResult> runs;
    for (const unsigned threads : {1u, 2u, 3u}) {
      auto runner = thread_runner(threads);
      Recorder rec;
      OptimiserSpec o = spec(algorithm, 1500);
      o.islands = 1;
      o.restart_after = 3;
      Problem p = sphere("sphere threads " + algorithm + std::to_string(threads));
      const auto smooth = p.fitness;
      p.fitness = [smooth](const std::vector<double>& x) { return std::floor(smooth(x) * 20) / 20; };
      runs.push_back(optimise(rec.wrap(p), o, "", false, *runner, nullptr));
      EXPECT_EQ(static_cast<long>(rec.points.size()), runs.back().evaluations) << algorithm << " " << threads;
    }
    for (std::size_t k = 1; k < runs.size(); ++k) {
      EXPECT_EQ(runs[k].best, runs[0].best) << algorithm;
      EXPECT_EQ(runs[k].best_x, runs[0].best_x) << algorithm;
      EXPECT_EQ(runs[k].evaluations, runs[0].evaluations) << algorithm;
      ASSERT_EQ(runs[k].convergence.size(), runs[0].convergence.size()) << algorithm;
      for (std::size_t r = 0; r < runs[0].convergence.size(); ++r)
        EXPECT_EQ(runs[k].convergence[r].best, runs[0].convergence[r].best) << algorithm << " round " << r;
    }
  }
}

// the polishes after a short search: compass search improves on the rounds' best; Levenberg-Marquardt
// on the sphere's residuals (x_i - 0.3 i) reaches its minimum, adds one convergence row per step,
// and every simulation of either is counted
TEST(Optimiser, PolishesFromTheRoundsBest) {
  auto runner = thread_runner(2);
  OptimiserSpec o = spec("cmaes", 100);
  o.islands = 1;
  o.polish_budget = 300;
  std::atomic<long> calls{0};
  Problem p = sphere("sphere polish");
  p.fitness = [&calls, f = p.fitness](const std::vector<double>& x) { return ++calls, f(x); };
  p.least_squares = [&calls](const std::vector<double>& x, std::vector<std::vector<double>>& blocks) {
    ++calls;
    blocks.assign(1, {});
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) blocks[0].push_back(x[i] - 0.3 * i), s += (x[i] - 0.3 * i) * (x[i] - 0.3 * i);
    return s;  // the score is the sum of squares itself here
  };
  const OptimiserResult rounds = optimise(p, o, "", false, *runner, nullptr);
  for (const std::string polish : {"compass_search", "levenberg_marquardt"}) {
    o.polish = polish;
    calls = 0;
    const OptimiserResult r = optimise(p, o, "", false, *runner, nullptr);
    EXPECT_LT(r.best, rounds.best) << polish;
    EXPECT_EQ(r.evaluations, calls.load()) << polish;
    EXPECT_LE(r.evaluations, rounds.evaluations + o.polish_budget + 10) << polish;
  }
  calls = 0;
  std::vector<RoundReport> reported;
  const OptimiserResult lm = optimise(p, o, "", false, *runner, [&](const RoundReport& r) { reported.push_back(r); });
  EXPECT_LT(lm.best, 1e-12);
  std::size_t steps = 0;
  for (const RoundReport& r : lm.convergence) steps += r.polish ? 1 : 0;
  EXPECT_GE(steps, 2u);
  EXPECT_EQ(lm.convergence.size(), lm.rounds + steps);
  EXPECT_EQ(reported.size(), lm.convergence.size());
  EXPECT_EQ(lm.convergence.back().best, lm.best);
  EXPECT_EQ(lm.convergence.back().evaluations, lm.evaluations);
}

}  // namespace
}  // namespace kanegen::fit
