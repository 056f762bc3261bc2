// kanegen import-autolev FILE.al -o MODEL.toml: translate an Autolev listing into a model file
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "kanegen/atomic_file.h"
#include "kanegen/gen/autolev.h"
#include "kanegen/gen/pipeline.h"
#include "kanegen/gen/spec.h"
#include "kanegen/gen/system.h"

namespace kanegen::cli {

void add_import_command(CLI::App& app) {
  struct Opts {
    std::string listing, out;
    bool quiet = false, permissive = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* cmd = app.add_subcommand("import-autolev", "translate an Autolev listing (.al) into a kanegen model file");
  cmd->add_option("FILE", o->listing, "Autolev listing (.al)")->required();
  cmd->add_option("-o,--out", o->out, "model file to write (default: FILE with .toml)");
  cmd->add_flag("-q,--quiet", o->quiet, "do not print the warnings (they are in the file's header too)");
  cmd->add_flag("--permissive", o->permissive,
                "unknown commands and statements that leave the equations of motion alone (linearisation, "
                "matrix elements) are warnings, not errors; constraints stay errors");
  cmd->callback([o]() {
    gen::AutolevImport im = gen::import_autolev(o->listing, gen::AutolevOptions{o->permissive});
    // the result must be a valid model: validate it before writing
    gen::imported_model_spec(im);
    std::string out = o->out;
    if (out.empty()) out = o->listing.substr(0, o->listing.size() - 3) + ".toml";
    kanegen::write_file_atomically(out, im.toml);
    if (!o->quiet)
      for (const auto& w : im.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::fprintf(stderr, "%s: %zu warnings; wrote %s\n", o->listing.c_str(), im.warnings.size(), out.c_str());
  });
}

}  // namespace kanegen::cli
