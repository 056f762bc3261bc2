// kanegen report DIR -o REPORT.html [--recording [NAME=]REC_DIR ...]: an output folder of run,
// match or diagnose as one HTML page, with recordings beside its simulations
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "commands.h"
#include "kanegen/report/folder.h"

namespace kanegen::cli {
namespace {

// [NAME=]REC_DIR as NAME ("" without one; a '/' before the '=' makes it part of the path) and REC_DIR
report::Recordings recordings_of(const std::vector<std::string>& args) {
  report::Recordings out;
  for (const std::string& a : args) {
    const std::size_t eq = a.find('=');
    const bool named = eq != std::string::npos && a.find('/') > eq;
    const std::string name = named ? a.substr(0, eq) : "", dir = named ? a.substr(eq + 1) : a;
    if (dir.empty()) throw std::runtime_error("--recording " + a + ": no recording folder after '='");
    if (!out.emplace(name, dir).second)
      throw std::runtime_error("--recording " + a + ": " + (name.empty() ? "a recording without a name" : name) +
                               " is given twice");
  }
  return out;
}

}  // namespace

void add_report_command(CLI::App& app) {
  struct Opts {
    std::string dir, out;
    std::vector<std::string> recordings;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "report", "an output folder of run, match or diagnose as one self-contained HTML page (docs/report.md)");
  cmd->add_option("DIR", o->dir, "output folder of kanegen run, match or diagnose")->required();
  cmd->add_option("-o,--out", o->out, "the HTML file to write")->required();
  cmd->add_option("--recording", o->recordings,
                  "[NAME=]REC_DIR: a recording drawn beside the simulation of trial NAME (run: a run's folder; "
                  "without NAME: a run's folder or a match's first trial); repeatable")
      ->allow_extra_args(false);
  cmd->callback([o]() {
    const std::size_t bytes = report::write_report(o->dir, o->out, recordings_of(o->recordings));
    fmt::print("{}: wrote {} ({:.0f} kB)\n", o->dir, o->out, bytes / 1000.0);
  });
}

}  // namespace kanegen::cli
