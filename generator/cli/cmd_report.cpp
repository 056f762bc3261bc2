// kanegen report DIR -o REPORT.html: an output folder of run, match or diagnose as one HTML page
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "kanegen/report/folder.h"

namespace kanegen::cli {

void add_report_command(CLI::App& app) {
  struct Opts {
    std::string dir, out;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand(
      "report", "an output folder of run, match or diagnose as one self-contained HTML page (docs/report.md)");
  cmd->add_option("DIR", o->dir, "output folder of kanegen run, match or diagnose")->required();
  cmd->add_option("-o,--out", o->out, "the HTML file to write")->required();
  cmd->callback([o]() {
    const std::size_t bytes = report::write_report(o->dir, o->out);
    fmt::print("{}: wrote {} ({:.0f} kB)\n", o->dir, o->out, bytes / 1000.0);
  });
}

}  // namespace kanegen::cli
