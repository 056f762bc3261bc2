// a match file read, with its scenario's model generated and loaded, and a match run (match_runner.h)
#include "match_runner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <list>
#include <mutex>

#include <fmt/format.h>

#include "kanegen/fit/match_output.h"
#include "kanegen/fit/pagmo_problem.h"
#ifdef KANEGEN_WITH_MPI
#include <mpi.h>

#include "kanegen/fit/mpi_runner.h"
#endif

namespace kanegen::cli {
namespace {

// the best point's largest score components, for the progress line
std::string largest_components(const fit::Objective& o, const std::vector<double>& x) {
  std::size_t first = 0;
  while (!o.spec().trials[first].fitted) ++first;
  const fit::TrialEvaluation e = o.evaluate(x, first);
  if (e.failed) return "failed: " + e.error;
  std::vector<std::pair<double, std::string>> parts;
  for (const fit::ComponentValue& c : e.score.root.of) parts.emplace_back(c.value, c.name);
  std::sort(parts.rbegin(), parts.rend());
  std::string s;
  for (std::size_t i = 0; i < std::min<std::size_t>(3, parts.size()); ++i)
    s += fmt::format("{}{} {:.2f}", i ? ", " : "", parts[i].second, parts[i].first);
  if (e.score.penalty > 0) s += fmt::format("; penalties {:.2f}", e.score.penalty);
  return s;
}

}  // namespace

#ifdef KANEGEN_WITH_MPI
namespace {

// rank 0, its outputs written: with a rank that never said goodbye (dead, or alive but hung)
// MPI_Finalize and mpirun would wait for it, so the job is ended by MPI_Abort, with exit code 0
void end_without(const std::vector<int>& silent) {
  if (silent.empty()) return;
  std::string ranks;
  for (int r : silent) ranks += fmt::format("{}{}", ranks.empty() ? "" : ", ", r);
  std::fprintf(stderr, "kanegen: rank%s %s did not end; the outputs are written, and the job is ended with "
               "MPI_Abort (exit code 0)\n", silent.size() > 1 ? "s" : "", ranks.c_str());
  std::fflush(stdout);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 0);
}

}  // namespace

void run_on_mpi_ranks(double silence_s, const std::function<void(fit::IslandRunner&)>& rank0,
                      const std::function<void(std::vector<LoadedMatch>& keep)>& worker_setup) {
  // No barrier at the start of MPI_Finalize (OpenMPI): with a process dead, OpenMPI 4.1's barrier
  // now and then waits for ever; the ranks need none, as rank 0 finalises only after every live
  // worker has said goodbye. A value the user set is kept.
  setenv("OMPI_MCA_async_mpi_finalize", "1", 0);
  // a worker's main thread sends its heartbeats while another thread evolves
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  try {
    if (rank > 0) {
      std::vector<LoadedMatch> keep;
      worker_setup(keep);
      fit::mpi_worker_loop();
    } else {
      auto runner = fit::mpi_runner(silence_s);
      rank0(*runner);
      end_without(runner->stop_workers());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kanegen (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
}
#endif

void resolve_problems_from_match_files() {
  fit::set_problem_resolver([](const std::string& key) {
    static const std::string prefix = "kanegen match ";
    if (key.rfind(prefix, 0) != 0) throw std::runtime_error(fmt::format("no problem registered as '{}'", key));
    static std::mutex loaded_mutex;
    static std::list<LoadedMatch> loaded;  // the objectives the problems call
    LoadedMatch m = load_match_and_model(key.substr(prefix.size()), {}, {});
    auto p = std::make_shared<fit::Problem>(m.objective->problem());
    if (p->name != key) throw std::runtime_error(fmt::format("'{}' builds the problem '{}'", key, p->name));
    std::lock_guard<std::mutex> lock(loaded_mutex);
    loaded.push_back(std::move(m));
    return p;
  });
}

LoadedMatch load_match_and_model(const std::string& path, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& match_sets) {
  fit::MatchSpec spec = fit::load_match(path, match_sets, sets);
  LoadedMatch m;
  simulate::ScenarioFile scenario = simulate::ScenarioFile::load(spec.scenario);
  m.model = load_runnable_model(simulate::scenario_model(scenario).file);
  m.objective = std::make_unique<fit::Objective>(std::move(spec), *m.model.model);
  return m;
}

// rank 0 (or the only process): the optimiser, its progress and the output folder
double optimise_and_write(const MatchOptions& o, fit::IslandRunner& runner) {
  LoadedMatch m = load_match_and_model(o.match, o.sets, o.match_sets);
  const fit::MatchSpec& spec = m.objective->spec();
  if (spec.parameters.empty())
    throw simulate::ScenarioError(fmt::format("{}: no [[parameter]] is left to vary (all removed; kanegen score scores "
                                              "a match without a search)",
                                              spec.tree.root().get("parameter")->at.str()));
  fit::OptimiserSpec os = spec.optimiser;
  if (o.budget > 0) os.budget = o.budget;
  if (o.seed >= 0) os.seed = static_cast<unsigned>(o.seed);
  if (o.islands > 0) os.islands = static_cast<unsigned>(o.islands);
  std::filesystem::create_directories(o.out);
  const fit::Objective& obj = *m.objective;
  auto report = [&](const fit::RoundReport& r) {
    if (o.quiet) return;
    fmt::print("{} {:4}: {:6} simulations, best {:.4f} ({}), {:.1f} simulations/s, ETA {:.0f} s\n",
               r.polish ? "polish" : "round", r.round, r.evaluations, r.best, largest_components(obj, r.best_x),
               r.evaluations_per_s, r.eta_s);
    std::fflush(stdout);
  };
  const fit::OptimiserResult r = fit::optimise(obj.problem(), os, o.out + "/checkpoint.bin", o.resume, runner, report);
  const long failed = obj.failures();
  fit::write_match_outputs(obj, r, o.out);
  if (!o.silent)
    fmt::print("{}: best score {:.4f} after {} simulations ({} failed) in {} rounds; wrote {}/score.json, best.toml\n",
               o.match, r.best, r.evaluations, failed, r.rounds, o.out);
  return r.best;
}

}  // namespace kanegen::cli
