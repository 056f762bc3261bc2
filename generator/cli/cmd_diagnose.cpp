// kanegen diagnose DIAG.toml -o OUTDIR [--quiet] [--mpi]: which physics the base model lacks, from
// a library of mechanisms, by forward selection with held-out trials (docs/diagnosis.md)
#include <memory>

#include "commands.h"
#include "diagnosis.h"
#include "match_runner.h"

namespace kanegen::cli {

void add_diagnose_command(CLI::App& app) {
  struct Opts {
    std::string file, out;
    bool quiet = false, mpi = false;
    double mpi_silence_s = 60;
    unsigned threads = 0;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("diagnose", "what physics a model lacks: mechanisms added, refitted, held-out checked (docs/diagnosis.md)");
  cmd->add_option("DIAG", o->file, "diagnosis file (.toml)")->required();
  cmd->add_option("-o,--out", o->out, "output folder (diagnosis.json, summary.txt, every step's files)")->required();
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->add_option("--threads", o->threads, kThreadsHelp);
#ifdef KANEGEN_WITH_MPI
  cmd->add_flag("--mpi", o->mpi, "every fit's islands on MPI ranks: mpirun -n N kanegen diagnose ... --mpi (rank 0 writes)");
  cmd->add_option("--mpi-silence", o->mpi_silence_s, kMpiSilenceHelp)->capture_default_str()->check(CLI::Range(2.0, 1e9));
#endif
  cmd->callback([o]() {
#ifdef KANEGEN_WITH_MPI
    // the fits' match files are written as the diagnosis goes: the workers build each problem
    // from its file when they are first sent one of its islands
    if (o->mpi)
      return run_on_mpi_ranks(
          o->mpi_silence_s, [o](fit::IslandRunner& runner) { run_diagnosis(load_diagnosis(o->file), o->out, o->quiet, runner); },
          [](std::vector<LoadedMatch>&) { resolve_problems_from_match_files(); });
#endif
    auto runner = fit::thread_runner(o->threads);
    run_diagnosis(load_diagnosis(o->file), o->out, o->quiet, *runner);
  });
}

}  // namespace kanegen::cli
