// kanegen: generate Kane's equations from model files, simulate and evaluate them.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cmd_spectral.h"
#include "commands.h"
#include "kanegen/gen/spec.h"
#include "kanegen/gen/version.h"
#include "kanegen/simulate/scenario_file.h"

int main(int argc, char** argv) {
  CLI::App app{"kanegen " KANEGEN_VERSION ": Kane's equations of motion from declarative model files"};
  app.require_subcommand(1);
  app.set_version_flag("--version", KANEGEN_VERSION);
  kanegen::cli::add_generate_command(app);
  kanegen::cli::add_simulate_command(app);
  kanegen::cli::add_run_command(app);
  kanegen::cli::add_match_command(app);
  kanegen::cli::add_residuals_command(app);
  kanegen::cli::add_diagnose_command(app);
  kanegen::cli::add_synthesize_command(app);
  kanegen::cli::add_eval_command(app);
  kanegen::cli::add_linearize_command(app);
  kanegen::cli::add_import_command(app);
  kanegen::cli::add_compare_command(app);
  kanegen::cli::add_spectral_command(app);
  kanegen::cli::add_recording_command(app);
  kanegen::cli::add_scale_command(app);
  kanegen::cli::add_report_command(app);
  kanegen::cli::add_cache_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const kanegen::simulate::ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const kanegen::gen::ModelError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kanegen: %s\n", e.what());
    return 1;
  }
  return 0;
}
