// the lockstep island optimiser (runtime/fit/optimiser.h) on closed-form problems: every algorithm
// finds the minimum of a shifted sphere; two runs with the same seed and islands give the same
// result; a run stopped and resumed from its checkpoint ends where the uninterrupted run does
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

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

}  // namespace
}  // namespace kanegen::fit
