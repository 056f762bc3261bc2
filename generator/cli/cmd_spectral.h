// `kanegen spectral`: power spectra, transfer functions, band summaries and peaks of the signals
// in a time-series CSV (thesis chapter 4; runtime/signal, docs/spectral.md).
#ifndef KANEGEN_CLI_CMD_SPECTRAL_H
#define KANEGEN_CLI_CMD_SPECTRAL_H

#include <CLI/CLI.hpp>

namespace kanegen::cli {

// adds the `spectral` subcommand to app; its callback does the work and throws
// std::runtime_error("file:line: what is wrong") on bad input
void add_spectral_command(CLI::App& app);

}  // namespace kanegen::cli

#endif
