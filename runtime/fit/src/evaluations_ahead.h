// kanegen fit: a population's simulations run in parallel for algorithms that pagmo 2.18 lets
// evaluate only one point at a time. cmaes samples a whole generation before it evaluates any of it,
// so a copy of the island, evolved with a problem that records the points it is asked for, names the
// generation's points; they are simulated on several threads, and the island is evolved again with
// the results at hand. The result is bit for bit the one-thread result, with each point simulated
// once. (pagmo's thread_bfe would need a batch-evaluating algorithm, and runs on TBB's pool, whose
// size is not the threads given here.)
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>

namespace kanegen::fit {

struct Problem;

// the fitness values known ahead of an evolution, and the points it asked for that were not known
class EvaluationsAhead {
 public:
  explicit EvaluationsAhead(std::size_t batch) : batch_(batch) {}
  // the known value of x; otherwise x is recorded and a stand-in returned (a full batch throws
  // BatchFull, which ends the copy's evolution)
  double fitness(const std::vector<double>& x);
  // simulates the recorded points on `threads` threads and makes them known
  void evaluate_recorded(const Problem& p, unsigned threads);
  bool recorded_any() const { return !recorded_.empty(); }
  struct BatchFull {};

 private:
  std::size_t batch_;
  std::mutex mutex_;
  std::map<std::vector<double>, double> known_;
  std::vector<std::vector<double>> recorded_;
};

// evolves (a, p) by `generations` evolve calls, with each generation's simulations on `threads`
// threads where the algorithm allows it (cmaes); otherwise, and with one thread, as pagmo does
void evolve_with_evaluations_ahead(pagmo::algorithm& a, pagmo::population& p, unsigned generations, unsigned threads);

// adds xs to p, simulated on `threads` threads, as p.push_back(x) for each x in turn would
void push_back_evaluated(pagmo::population& p, const std::vector<std::vector<double>>& xs, unsigned threads);

// fn(i) for i < n on `threads` threads (at least one); the first exception is rethrown at the end
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn);

}  // namespace kanegen::fit
