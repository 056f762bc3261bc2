// kanegen fit: a Problem (optimiser.h) as a pagmo user-defined problem. It serialises as the key the
// problem is registered under, so that a checkpoint's populations reattach to the problem of the
// resumed run.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>

#include "kanegen/fit/optimiser.h"

namespace kanegen::fit {

void register_problem(const std::string& key, std::shared_ptr<const Problem> p);
// the problem registered as `key`; one not registered is asked of the resolver (when set) and
// registered; throws when there is none
std::shared_ptr<const Problem> registered_problem(const std::string& key);
// how a process that did not build a problem itself (an MPI worker of a run whose problems are
// made as it goes) builds it from its key
void set_problem_resolver(std::function<std::shared_ptr<const Problem>(const std::string& key)> resolver);

// evolve one serialised island (algorithm, population) by `generations` evolve calls, its
// simulations on `threads` threads where its algorithm allows (evaluations_ahead.h); the MPI workers
// and the thread runner both call it
std::string evolve_island(const std::string& island, unsigned generations, unsigned threads = 1);

class EvaluationsAhead;

struct PagmoProblem {
  std::string key;
  std::shared_ptr<const Problem> p;
  std::shared_ptr<EvaluationsAhead> ahead;  // when set, answers fitness (not serialised)
  PagmoProblem() = default;
  explicit PagmoProblem(std::string k) : key(std::move(k)), p(registered_problem(key)) {}
  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {p->lower, p->upper}; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  std::string get_name() const { return p ? p->name : key; }
  template <typename Archive>
  void save(Archive& ar, unsigned) const {
    ar << key;
  }
  template <typename Archive>
  void load(Archive& ar, unsigned) {
    ar >> key;
    p = registered_problem(key);
  }
  BOOST_SERIALIZATION_SPLIT_MEMBER()
};

}  // namespace kanegen::fit

PAGMO_S11N_PROBLEM_EXPORT_KEY(kanegen::fit::PagmoProblem)
