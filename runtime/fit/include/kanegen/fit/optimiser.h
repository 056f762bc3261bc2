// kanegen fit: the optimiser of a match: pagmo 2 algorithms on islands that evolve in lockstep
// rounds (each island one thread, or one MPI rank), with a ring migration between rounds done here,
// so that the result depends on the seed and the number of islands only, never on thread or rank
// timing. The state (every island's algorithm and population, pagmo's own serialisation) is written
// atomically after every round; a run resumed from it ends with the result of the uninterrupted run.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kanegen/fit/match_file.h"

namespace kanegen::fit {

// what is minimised: f(x (n)) for x within [lower, upper] (n); thread-safe, never throws
struct Problem {
  std::vector<double> lower, upper, start;  // (n); start: the first individual of island 0
  std::function<double(const std::vector<double>&)> fitness;
  // optional, for a least-squares polish: f(x), with `blocks` set to residuals whose squares sum
  // to about f^2 (score.h's least_squares_residuals); a block's size may change with x; empty
  // blocks for a failed evaluation. Thread-safe, never throws.
  std::function<double(const std::vector<double>& x, std::vector<std::vector<double>>& blocks)> least_squares;
  std::string name;
};

// one line per round (progress) and the convergence log
struct RoundReport {
  unsigned round = 0;
  long evaluations = 0;          // simulations so far
  double best = 0;               // best score so far
  std::vector<double> best_x;    // its decision vector
  double wall_s = 0;             // since the run (or its resume) began
  double evaluations_per_s = 0;
  double eta_s = 0;              // to the budget
  bool polish = false;           // a step of the least-squares polish, after the rounds
};

// runs islands' evolutions of one round: evolve(algorithms, populations) in place. The default runs
// each island in its own thread; an MPI runner ships them to worker ranks (mpi_runner.h).
class IslandRunner {
 public:
  virtual ~IslandRunner() = default;
  // serialised (algorithm, population) per island in, evolved ones out (generations each)
  virtual std::vector<std::string> evolve(const std::vector<std::string>& islands, unsigned generations) = 0;
  // the threads this process simulates on (the first populations, restarts)
  virtual unsigned threads() const { return 1; }
};
// islands on `threads` threads (0: the machine's cores), shared out among the islands of a round;
// an island with more than one thread simulates its generation in parallel where its algorithm
// allows (cmaes). The result does not depend on the threads.
std::unique_ptr<IslandRunner> thread_runner(unsigned threads = 0);

struct OptimiserResult {
  std::vector<double> best_x;
  double best = 0;
  long evaluations = 0;
  unsigned rounds = 0;
  std::vector<RoundReport> convergence;
};

// minimise `problem` with options `o`; checkpoint: the state file (written after each round; with
// resume, read first when it exists). report: called after every round. The problem is registered
// under its name, which the checkpoint's populations carry: a resumed run gives the same name.
OptimiserResult optimise(const Problem& problem, const OptimiserSpec& o, const std::string& checkpoint, bool resume,
                         IslandRunner& runner, const std::function<void(const RoundReport&)>& report);

}  // namespace kanegen::fit
