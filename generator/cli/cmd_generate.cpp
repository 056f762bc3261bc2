// kanegen generate MODEL -o DIR: write <name>.h and <name>.cpp
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "kanegen/gen/pipeline.h"

namespace kanegen::cli {

void add_generate_command(CLI::App& app) {
  struct Opts {
    std::string model, out_dir = ".", source_root, depfile, name;
    bool stats = false, no_derivatives = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("generate", "derive the equations of motion of MODEL and write C++ to DIR");
  cmd->add_option("MODEL", o->model, "model file (.toml)")->required();
  cmd->add_option("-o,--out", o->out_dir, "output folder (default .)");
  cmd->add_option("--source-root", o->source_root, "name the model file relative to this folder in the banner");
  cmd->add_option("--depfile", o->depfile, "also write a Makefile-style list of every model file read");
  cmd->add_option("--name", o->name, "name the generated model NAME (files NAME.h/.cpp, kanegen_model_NAME)");
  cmd->add_flag("--stats", o->stats, "print sizes and timings");
  cmd->add_flag("--no-derivatives", o->no_derivatives,
                "leave out the first derivatives (simulations then form their Jacobians by difference quotients)");
  cmd->callback([o]() {
    gen::GeneratedModel g = gen::generate_model(o->model, o->source_root, o->name, !o->no_derivatives);
    gen::write_generated(g, o->out_dir, o->depfile);
    if (o->stats)
      fmt::print("{}: nq={} nu={} intermediates={} derivative intermediates={} operations={} derive={:.3f}s "
                 "differentiate={:.3f}s emit={:.3f}s\n",
                 g.system.name, g.system.q.size(), g.system.u.size(), g.equations.intermediates.size(),
                 g.derivatives.intermediates.size(), g.code.operations, g.derive_seconds, g.differentiate_seconds,
                 g.emit_seconds);
  });
}

}  // namespace kanegen::cli
