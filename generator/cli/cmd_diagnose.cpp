// kanegen diagnose DIAG.toml -o OUTDIR [--quiet]: which physics the base model lacks, from a
// library of mechanisms, by forward selection with held-out trials (docs/diagnosis.md)
#include <memory>

#include "commands.h"
#include "diagnosis.h"

namespace kanegen::cli {

void add_diagnose_command(CLI::App& app) {
  struct Opts {
    std::string file, out;
    bool quiet = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("diagnose", "what physics a model lacks: mechanisms added, refitted, held-out checked (docs/diagnosis.md)");
  cmd->add_option("DIAG", o->file, "diagnosis file (.toml)")->required();
  cmd->add_option("-o,--out", o->out, "output folder (diagnosis.json, summary.txt, every step's files)")->required();
  cmd->add_flag("--quiet", o->quiet, "no progress lines");
  cmd->callback([o]() { run_diagnosis(load_diagnosis(o->file), o->out, o->quiet); });
}

}  // namespace kanegen::cli
