// kanegen match MATCH.toml -o OUTDIR [--budget N] [--seed S] [--islands K] [--threads T] [--resume] [--quiet]
// kanegen score MATCH.toml [--set name=value ...]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "jit.h"
#include "match_runner.h"
#include "kanegen/fit/match_output.h"
#include "kanegen/fit/objective.h"
#include "kanegen/fit/pagmo_problem.h"
#include "kanegen/fit/score_json.h"

namespace kanegen::cli {
void add_match_command(CLI::App& app) {
  using Opts = MatchOptions;
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("match", "fit a scenario to recordings (docs/match-format.md)");
  cmd->add_option("MATCH", o->match, "match file (.toml)")->required();
  cmd->add_option("-o,--out", o->out, "output folder (score.json, best.toml, convergence.csv, per trial)")->required();
  cmd->add_option("--budget", o->budget, "simulations (default: the match file's)");
  cmd->add_option("--seed", o->seed, "seed (default: the match file's)");
  cmd->add_option("--islands", o->islands, "islands (default: the match file's)");
  cmd->add_option("--threads", o->threads, kThreadsHelp);
  cmd->add_flag("--resume", o->resume, "continue from OUTDIR/checkpoint.bin");
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
#ifdef KANEGEN_WITH_MPI
  cmd->add_flag("--mpi", o->mpi, "islands on MPI ranks: mpirun -n N kanegen match ... --mpi (rank 0 writes)");
  cmd->add_option("--mpi-silence", o->mpi_silence_s, kMpiSilenceHelp)->capture_default_str()->check(CLI::Range(2.0, 1e9));
#endif
  cmd->add_option("--set", o->sets, "name=value: a number of the scenario")->take_all();
  cmd->add_option("--match-set", o->match_sets,
                  "name=value: a value of the match file (e.g. trial.NAME.recording=DIR, optimiser.population=20)")
      ->take_all();
  cmd->callback([o]() {
#ifdef KANEGEN_WITH_MPI
    // the workers build the match's problem as rank 0 does, with the same sets
    if (o->mpi)
      return run_on_mpi_ranks(o->mpi_silence_s, [o](fit::IslandRunner& runner) { optimise_and_write(*o, runner); },
                              [o](std::vector<LoadedMatch>& keep) {
                                keep.push_back(load_match_and_model(o->match, o->sets, o->match_sets));
                                const fit::Problem p = keep.back().objective->problem();
                                fit::register_problem(p.name, std::make_shared<fit::Problem>(p));
                              });
#endif
    auto runner = fit::thread_runner(o->threads);
    optimise_and_write(*o, *runner);
  });

  auto s = std::make_shared<Opts>();
  CLI::App* sc = app.add_subcommand("score", "score one simulation of a match's scenario against its recordings, as JSON");
  sc->add_option("MATCH", s->match, "match file (.toml)")->required();
  sc->add_option("--set", s->sets, "name=value: a number of the scenario")->take_all();
  sc->add_option("--match-set", s->match_sets, "name=value: a value of the match file")->take_all();
  sc->callback([s]() {
    LoadedMatch m = load_match_and_model(s->match, s->sets, s->match_sets);
    const fit::Objective& obj = *m.objective;
    nlohmann::ordered_json j;
    const std::vector<double> x = obj.problem().start;
    for (std::size_t k = 0; k < obj.spec().trials.size(); ++k) {
      const fit::TrialEvaluation e = obj.evaluate(x, k);
      nlohmann::ordered_json t = e.failed ? nlohmann::ordered_json{{"total", e.score.total}, {"error", e.error}}
                                          : fit::to_json(e.score);
      t["fitted"] = e.fitted;
      j[e.trial] = t;
    }
    fmt::print("{}\n", j.dump(2));
  });
}

}  // namespace kanegen::cli
