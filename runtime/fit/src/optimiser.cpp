// kanegen fit: lockstep island rounds over pagmo 2 algorithms (optimiser.h). pagmo's archipelago
// migrates asynchronously while islands evolve, so its results depend on thread timing; here every
// island evolves one round on its own, then the ring migration is done between rounds, in island
// order, and the whole state is serialised (pagmo's Boost serialisation) for the checkpoint.
#include "kanegen/fit/optimiser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <random>
#include <thread>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <fmt/format.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/utils/generic.hpp>

#include "kanegen/atomic_file.h"
#include "kanegen/fit/pagmo_problem.h"
#include "evaluations_ahead.h"
#include "kanegen/fit/least_squares_polish.h"

PAGMO_S11N_PROBLEM_IMPLEMENT(kanegen::fit::PagmoProblem)

namespace kanegen::fit {

pagmo::vector_double PagmoProblem::fitness(const pagmo::vector_double& x) const {
  return {ahead ? ahead->fitness(x) : p->fitness(x)};
}
namespace {

// ---- the problems a checkpoint names, by key -----------------------------------------------
std::mutex registry_mutex;
std::map<std::string, std::shared_ptr<const Problem>>& registry() {
  static std::map<std::string, std::shared_ptr<const Problem>> r;
  return r;
}

// builds a problem not registered from its key (set_problem_resolver)
std::function<std::shared_ptr<const Problem>(const std::string&)>& resolver() {
  static std::function<std::shared_ptr<const Problem>(const std::string&)> r;
  return r;
}

}  // namespace

std::shared_ptr<const Problem> registered_problem(const std::string& key) {
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    const auto it = registry().find(key);
    if (it != registry().end()) return it->second;
    if (!resolver()) throw std::runtime_error(fmt::format("no problem registered as '{}'", key));
  }
  // built outside the lock (it may load and compile a model)
  std::shared_ptr<const Problem> p = resolver()(key);
  register_problem(key, p);
  return p;
}

void set_problem_resolver(std::function<std::shared_ptr<const Problem>(const std::string& key)> r) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  resolver() = std::move(r);
}

void register_problem(const std::string& key, std::shared_ptr<const Problem> p) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  registry()[key] = std::move(p);
}

namespace {

// ---- islands as text: (algorithm, population) ------------------------------------------------
std::string pack(const pagmo::algorithm& a, const pagmo::population& p) {
  std::ostringstream os;
  {
    boost::archive::binary_oarchive ar(os);
    ar << a << p;
  }
  return os.str();
}

void unpack(const std::string& s, pagmo::algorithm& a, pagmo::population& p) {
  std::istringstream is(s);
  boost::archive::binary_iarchive ar(is);
  ar >> a >> p;
}

// each island's share of the threads (at least one)
unsigned threads_per_island(unsigned threads, std::size_t islands) {
  return std::max<unsigned>(1, threads / std::max<std::size_t>(1, islands));
}

class ThreadRunner : public IslandRunner {
 public:
  explicit ThreadRunner(unsigned threads) : threads_(threads) {}
  std::vector<std::string> evolve(const std::vector<std::string>& islands, unsigned generations) override {
    std::vector<std::string> out(islands.size());
    const unsigned each = threads_per_island(threads_, islands.size());
    parallel_for(islands.size(), islands.size(),
                 [&](std::size_t i) { out[i] = evolve_island(islands[i], generations, each); });
    return out;
  }
  unsigned threads() const override { return threads_; }

 private:
  unsigned threads_;
};

// the algorithm of an island: pagmo's, one round's generations per evolve call, its state kept
// between calls where pagmo's serialisation keeps it (cmaes, sade; sga has none)
pagmo::algorithm make_algorithm(const OptimiserSpec& o, unsigned seed, std::size_t dim) {
  const unsigned g = o.generations_per_round;
  if (o.algorithm == "cmaes") return pagmo::algorithm{pagmo::cmaes(g, -1, -1, -1, -1, o.sigma0, 0.0, 0.0, true, true, seed)};
  if (o.algorithm == "sga")
    return pagmo::algorithm{pagmo::sga(g, .90, 1., 0.02, 1., 2u, "exponential", "polynomial", "tournament", seed)};
  if (o.algorithm == "sade") return pagmo::algorithm{pagmo::sade(g, 2u, 1u, 0.0, 0.0, true, seed)};
  // de1220's and pso_gen's memory does not survive pagmo's serialisation (the checkpoint's and MPI's
  // form of an island): they start each round from the population
  if (o.algorithm == "de1220")
    return pagmo::algorithm{pagmo::de1220(g, pagmo::de1220_statics<void>::allowed_variants, 1u, 0.0, 0.0, false, seed)};
  if (o.algorithm == "pso_gen")
    return pagmo::algorithm{pagmo::pso_gen(g, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (o.algorithm == "simulated_annealing") {
    // each round one anneal from T = 10 to 0.1 in 10 steps (Corana), from the island's best, of about
    // one population's worth of simulations (bins of the dimension)
    const unsigned bin = std::max(1u, static_cast<unsigned>(o.population * g / (10 * std::max<std::size_t>(1, dim))));
    return pagmo::algorithm{pagmo::simulated_annealing(10., .1, 10u, 1u, bin, 1., seed)};
  }
  throw std::invalid_argument("unknown algorithm " + o.algorithm);
}

struct State {
  unsigned round = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::vector<unsigned> stale;      // rounds since each island's champion improved
  std::vector<double> island_best;  // each island's champion at the last round
  std::vector<std::string> islands;
  std::vector<RoundReport> convergence;
};

std::string pack_state(const State& s) {
  std::ostringstream os;
  {
    boost::archive::binary_oarchive ar(os);
    std::vector<unsigned> rounds;
    std::vector<long> evals;
    std::vector<double> bests, walls;
    std::vector<std::vector<double>> xs;
    for (const RoundReport& r : s.convergence) {
      rounds.push_back(r.round);
      evals.push_back(r.evaluations);
      bests.push_back(r.best);
      walls.push_back(r.wall_s);
      xs.push_back(r.best_x);
    }
    ar << s.round << s.best << s.best_x << s.stale << s.island_best << s.islands << rounds << evals << bests << walls << xs;
  }
  return os.str();
}

State unpack_state(const std::string& text) {
  State s;
  std::istringstream is(text);
  boost::archive::binary_iarchive ar(is);
  std::vector<unsigned> rounds;
  std::vector<long> evals;
  std::vector<double> bests, walls;
  std::vector<std::vector<double>> xs;
  ar >> s.round >> s.best >> s.best_x >> s.stale >> s.island_best >> s.islands >> rounds >> evals >> bests >> walls >> xs;
  for (std::size_t k = 0; k < rounds.size(); ++k)
    s.convergence.push_back(RoundReport{rounds[k], evals[k], bests[k], xs[k], walls[k], 0, 0});
  return s;
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot read the checkpoint", path));
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// a point about `start`: normal with spread x each range as standard deviation, clipped to the bounds
std::vector<double> around(const std::vector<double>& start, const Problem& p, double spread,
                           pagmo::detail::random_engine_type& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x(start.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = std::clamp(start[k] + spread * (p.upper[k] - p.lower[k]) * normal(rng), p.lower[k], p.upper[k]);
  return x;
}

// the first islands: populations seeded from the seed and the island's index, the first
// individual of island 0 the start point, the others uniform in the bounds or about the start;
// simulated in parallel, the threads shared out among the islands
std::vector<std::string> first_islands(const std::string& key, const Problem& p, const OptimiserSpec& o,
                                       const std::vector<double>& start, unsigned threads) {
  std::vector<std::string> out(o.islands);
  const bool about_start = o.first_population == "around_start";
  const unsigned each = threads_per_island(threads, o.islands);
  parallel_for(o.islands, o.islands, [&](std::size_t i) {
    const pagmo::problem prob{PagmoProblem{key}};
    const unsigned seed = o.seed * 1000u + static_cast<unsigned>(i);
    pagmo::population pop(prob, 0u, seed + 500u);
    pagmo::detail::random_engine_type rng(seed + 250u);
    std::vector<std::vector<double>> xs;
    if (i == 0) xs.push_back(start);
    while (xs.size() < o.population)
      xs.push_back(about_start ? around(start, p, o.start_spread, rng) : pagmo::random_decision_vector(prob, rng));
    push_back_evaluated(pop, xs, each);
    out[i] = pack(make_algorithm(o, seed, p.lower.size()), pop);
  });
  return out;
}

long evaluations_of(const std::vector<std::string>& islands) {
  long n = 0;
  for (const std::string& s : islands) {
    pagmo::algorithm a;
    pagmo::population p;
    unpack(s, a, p);
    n += static_cast<long>(p.get_problem().get_fevals());
  }
  return n;
}

// ring migration in island order: island i's champion replaces island i+1's worst when better;
// islands stale for restart_after rounds are re-drawn around nothing but their champion
void between_rounds(State& st, const OptimiserSpec& o, unsigned threads) {
  const std::size_t n = st.islands.size();
  std::vector<pagmo::algorithm> algos(n);
  std::vector<pagmo::population> pops(n);
  for (std::size_t i = 0; i < n; ++i) unpack(st.islands[i], algos[i], pops[i]);
  std::vector<std::pair<std::vector<double>, std::vector<double>>> champions;
  for (const auto& p : pops) champions.emplace_back(p.champion_x(), p.champion_f());
  if (n > 1)
    for (std::size_t i = 0; i < n; ++i) {
      pagmo::population& to = pops[(i + 1) % n];
      const auto w = to.worst_idx();
      if (champions[i].second[0] < to.get_f()[w][0]) to.set_xf(w, champions[i].first, champions[i].second);
    }
  st.stale.resize(n, 0);
  st.island_best.resize(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const double b = pops[i].champion_f()[0];
    st.stale[i] = b < st.island_best[i] ? 0 : st.stale[i] + 1;
    st.island_best[i] = std::min(st.island_best[i], b);
    if (o.restart_after > 0 && st.stale[i] >= o.restart_after) {
      // restart: a fresh population (drawn from the population's own generator) around nothing
      // but the champion, and a fresh algorithm state
      const auto cx = pops[i].champion_x();
      const auto cf = pops[i].champion_f();
      const unsigned seed = o.seed * 1000u + static_cast<unsigned>(i) + 7919u * st.round;
      pagmo::population fresh(pops[i].get_problem(), 0u, seed);
      pagmo::detail::random_engine_type rng(seed + 250u);
      fresh.push_back(cx, cf);
      std::vector<std::vector<double>> xs(o.population > 1 ? o.population - 1 : 0);
      for (auto& x : xs) x = pagmo::random_decision_vector(fresh.get_problem(), rng);
      push_back_evaluated(fresh, xs, threads);
      pops[i] = fresh;
      algos[i] = make_algorithm(o, seed, cx.size());
      st.stale[i] = 0;
    }
    if (pops[i].champion_f()[0] < st.best) {
      st.best = pops[i].champion_f()[0];
      st.best_x = pops[i].champion_x();
    }
  }
  for (std::size_t i = 0; i < n; ++i) st.islands[i] = pack(algos[i], pops[i]);
}

// a local search from the best (compass search), its simulations counted with the budget's
void polish_by_compass_search(State& st, const std::string& key, const OptimiserSpec& o) {
  const pagmo::problem prob{PagmoProblem{key}};
  pagmo::population pop(prob, 0u, o.seed);
  pop.push_back(st.best_x);
  pagmo::algorithm cs{pagmo::compass_search(static_cast<unsigned>(o.polish_budget), 0.05, 1e-4, 0.5)};
  pop = cs.evolve(pop);
  if (pop.champion_f()[0] < st.best) {
    st.best = pop.champion_f()[0];
    st.best_x = pop.champion_x();
  }
  RoundReport& last = st.convergence.back();
  last.evaluations += static_cast<long>(pop.get_problem().get_fevals());
  last.best = st.best;
  last.best_x = st.best_x;
}

// Levenberg-Marquardt from the best (least_squares_polish.h): a convergence row and a report after
// each of its steps, with the last round's number
void polish_by_least_squares(State& st, const Problem& problem, const OptimiserSpec& o, unsigned threads,
                             const std::function<void(const RoundReport&)>& report) {
  const RoundReport last = st.convergence.back();
  const auto t0 = std::chrono::steady_clock::now();
  auto step = [&](long evaluations, double best, const std::vector<double>& best_x) {
    RoundReport r = last;
    r.evaluations = last.evaluations + evaluations;
    if (best < last.best) {
      r.best = best;
      r.best_x = best_x;
    }
    r.wall_s = last.wall_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.evaluations_per_s = r.wall_s > last.wall_s ? evaluations / (r.wall_s - last.wall_s) : 0;
    r.eta_s = r.evaluations_per_s > 0 ? std::max(0L, o.polish_budget - evaluations) / r.evaluations_per_s : 0;
    r.polish = true;
    st.convergence.push_back(r);
    if (report) report(r);
  };
  const PolishResult p = polish_least_squares(problem, st.best_x, o.polish_budget, o.target, threads, step);
  if (p.best < st.best) {
    st.best = p.best;
    st.best_x = p.best_x;
  }
  RoundReport& end = st.convergence.back();
  end.evaluations = last.evaluations + p.evaluations;
  end.best = st.best;
  end.best_x = st.best_x;
}

}  // namespace

std::unique_ptr<IslandRunner> thread_runner(unsigned threads) {
  return std::make_unique<ThreadRunner>(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency()));
}

std::string evolve_island(const std::string& island, unsigned generations, unsigned threads) {
  pagmo::algorithm a;
  pagmo::population p;
  unpack(island, a, p);
  evolve_with_evaluations_ahead(a, p, generations, threads);
  return pack(a, p);
}

OptimiserResult optimise(const Problem& problem, const OptimiserSpec& o, const std::string& checkpoint, bool resume,
                         IslandRunner& runner, const std::function<void(const RoundReport&)>& report) {
  const std::string key = problem.name;
  register_problem(key, std::make_shared<Problem>(problem));
  State st;
  if (resume && std::filesystem::exists(checkpoint)) {
    st = unpack_state(read_all(checkpoint));
  } else {
    st.islands = first_islands(key, problem, o, problem.start, runner.threads());
    between_rounds(st, o, runner.threads());  // the first champions, and a first migration
  }
  const auto t0 = std::chrono::steady_clock::now();
  long evals = evaluations_of(st.islands);
  const long evals0 = evals;
  while (evals < o.budget && !(o.target > 0 && st.best <= o.target)) {
    st.islands = runner.evolve(st.islands, 1);
    between_rounds(st, o, runner.threads());
    ++st.round;
    evals = evaluations_of(st.islands);
    RoundReport r;
    r.round = st.round;
    r.evaluations = evals;
    r.best = st.best;
    r.best_x = st.best_x;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.evaluations_per_s = r.wall_s > 0 ? (evals - evals0) / r.wall_s : 0;
    r.eta_s = r.evaluations_per_s > 0 ? std::max(0L, o.budget - evals) / r.evaluations_per_s : 0;
    st.convergence.push_back(r);
    if (!checkpoint.empty()) write_file_atomically(checkpoint, pack_state(st));
    if (report) report(r);
  }
  if (o.polish == "compass_search" && !st.convergence.empty()) polish_by_compass_search(st, key, o);
  if (o.polish == "levenberg_marquardt" && !st.convergence.empty() && !(o.target > 0 && st.best <= o.target))
    polish_by_least_squares(st, problem, o, runner.threads(), report);
  OptimiserResult res;
  res.best = st.best;
  res.best_x = st.best_x;
  res.evaluations = st.convergence.empty() ? evals : st.convergence.back().evaluations;
  res.rounds = st.round;
  res.convergence = st.convergence;
  return res;
}

}  // namespace kanegen::fit
