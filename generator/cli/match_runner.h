// a match file read, with its scenario's model generated and loaded, and a match run to its output
// folder (kanegen match, score, residuals, diagnose)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "jit.h"
#include "kanegen/fit/objective.h"
#include "kanegen/fit/optimiser.h"

namespace kanegen::cli {

struct LoadedMatch {
  RunnableModel model;
  std::unique_ptr<fit::Objective> objective;
};

// sets: scenario "name=value" for every trial; match_sets: values of the match file
LoadedMatch load_match_and_model(const std::string& path, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& match_sets);

struct MatchOptions {
  std::string match, out;
  long budget = 0;                 // > 0: replaces the file's
  long seed = -1, islands = 0;     // >= 0, > 0: replace the file's
  unsigned threads = 0;            // simulation threads (0: the machine's cores)
  bool resume = false, quiet = false, mpi = false;
  double mpi_silence_s = 60;       // a worker rank silent this long is taken for dead
  bool silent = false;             // not even the closing line
  std::vector<std::string> sets, match_sets;
};

// where the simulation at the match's start point differs from each trial's recording
// (docs/residuals.md): phases "NAME=FROM:TO", bands "2-14,16-26", state column glob patterns (empty:
// every column), the `top` cells (0: all); defined in cmd_residuals.cpp
nlohmann::ordered_json residuals_json(const fit::Objective& objective, const std::vector<std::string>& phases,
                                      const std::string& bands, const std::vector<std::string>& state_patterns,
                                      std::size_t top);

// problems not registered are built from their key ("kanegen match <match file>"), the file's
// match loaded and kept for the process's life: for MPI workers of runs that write their match
// files as they go (kanegen diagnose --mpi)
void resolve_problems_from_match_files();

// the help of --threads (match, diagnose)
inline constexpr const char* kThreadsHelp =
    "threads to simulate on (default: the machine's cores), shared out among a round's islands; "
    "the result does not depend on them";

#ifdef KANEGEN_WITH_MPI
// the help of --mpi-silence (match, diagnose)
inline constexpr const char* kMpiSilenceHelp =
    "seconds a worker rank may be silent before it is taken for dead and its island evolved elsewhere "
    "(at least 2: a worker sends a heartbeat every second; run under mpirun --enable-recovery, or a dying "
    "process ends the job)";

// under mpirun: rank 0 runs `rank0` with a runner that evolves the islands on the other ranks;
// these first run `worker_setup` (to register or resolve the problems they will be sent; what it
// loads is kept in `keep` for their life), then evolve what rank 0 sends until it is done. A worker
// silent for `silence_s` is taken for dead (fit::mpi_runner). An error on any rank ends the job.
void run_on_mpi_ranks(double silence_s, const std::function<void(fit::IslandRunner&)>& rank0,
                      const std::function<void(std::vector<LoadedMatch>& keep)>& worker_setup);
#endif

// the optimiser with its progress lines, then the output folder (docs/match-format.md); returns
// the best score
double optimise_and_write(const MatchOptions& o, fit::IslandRunner& runner);

}  // namespace kanegen::cli
