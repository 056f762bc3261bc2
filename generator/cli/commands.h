// kanegen CLI subcommands; each adds itself to the app with its options and callback.
#pragma once

#include <CLI/CLI.hpp>

namespace kanegen::cli {

void add_generate_command(CLI::App& app);
void add_cache_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_linearize_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_match_command(CLI::App& app);
void add_residuals_command(CLI::App& app);
void add_diagnose_command(CLI::App& app);
void add_synthesize_command(CLI::App& app);
void add_recording_command(CLI::App& app);
void add_scale_command(CLI::App& app);
void add_report_command(CLI::App& app);

}  // namespace kanegen::cli
