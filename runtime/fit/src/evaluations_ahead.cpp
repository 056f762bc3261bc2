// kanegen fit: a generation's simulations in parallel (evaluations_ahead.h)
#include "evaluations_ahead.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <thread>

#include <pagmo/algorithms/cmaes.hpp>

#include "kanegen/fit/optimiser.h"
#include "kanegen/fit/pagmo_problem.h"

namespace kanegen::fit {

double EvaluationsAhead::fitness(const std::vector<double>& x) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = known_.find(x);
  if (it != known_.end()) return it->second;
  recorded_.push_back(x);
  if (recorded_.size() >= batch_) throw BatchFull{};
  return std::numeric_limits<double>::infinity();
}

void EvaluationsAhead::evaluate_recorded(const Problem& p, unsigned threads) {
  std::vector<std::vector<double>> xs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    xs.swap(recorded_);
  }
  std::vector<double> f(xs.size());
  parallel_for(xs.size(), threads, [&](std::size_t i) { f[i] = p.fitness(xs[i]); });
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < xs.size(); ++i) known_.emplace(xs[i], f[i]);
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(n);
  auto work = [&] {
    for (std::size_t i; (i = next++) < n;) try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<std::size_t>(std::max(1u, threads), n); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

namespace {

// the points an evolve call asks for at once: cmaes samples its whole population first
std::size_t batch_of(const pagmo::algorithm& a, const pagmo::population& p) {
  return a.extract<pagmo::cmaes>() ? p.size() : 0;
}

PagmoProblem& udp_of(pagmo::population& p) { return *p.get_problem().extract<PagmoProblem>(); }

}  // namespace

void evolve_with_evaluations_ahead(pagmo::algorithm& a, pagmo::population& p, unsigned generations, unsigned threads) {
  const std::size_t batch = batch_of(a, p);
  if (threads <= 1 || batch < 2 || !p.get_problem().extract<PagmoProblem>()) {
    for (unsigned g = 0; g < generations; ++g) p = a.evolve(p);
    return;
  }
  // copies of the island evolve until one has asked only for known points: that copy's evolution is
  // the island's. Each copy before it ends at its first unknown batch, which is then simulated.
  auto ahead = std::make_shared<EvaluationsAhead>(batch);
  for (;;) {
    pagmo::algorithm a2 = a;
    pagmo::population p2 = p;
    udp_of(p2).ahead = ahead;
    try {
      for (unsigned g = 0; g < generations; ++g) p2 = a2.evolve(p2);
    } catch (const EvaluationsAhead::BatchFull&) {
    }
    if (!ahead->recorded_any()) {
      udp_of(p2).ahead = nullptr;
      a = std::move(a2);
      p = std::move(p2);
      return;
    }
    ahead->evaluate_recorded(*udp_of(p).p, threads);
  }
}

void push_back_evaluated(pagmo::population& p, const std::vector<std::vector<double>>& xs, unsigned threads) {
  const PagmoProblem* udp = p.get_problem().extract<PagmoProblem>();
  if (threads <= 1 || !udp) {
    for (const auto& x : xs) p.push_back(x);
    return;
  }
  std::vector<double> f(xs.size());
  parallel_for(xs.size(), threads, [&](std::size_t i) { f[i] = udp->p->fitness(xs[i]); });
  for (std::size_t i = 0; i < xs.size(); ++i) p.push_back(xs[i], {f[i]});
  p.get_problem().increment_fevals(xs.size());
}

}  // namespace kanegen::fit
