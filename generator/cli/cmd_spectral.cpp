#include "cmd_spectral.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kanegen/atomic_file.h"
#include "kanegen/signal/csv_table.h"
#include "kanegen/signal/events.h"
#include "kanegen/signal/spectrum.h"

namespace kanegen::cli {

namespace {

namespace ks = kanegen::signal;

const char* const conventions_help = R"(Conventions (thesis section 4.3.2, docs/spectral.md):
  INPUT.csv  header row, `time` (s) first, one column per signal, constant time step (as written by
             `kanegen simulate`). Every column after `time` is analysed.
  window     N = window*fs samples from the first row at or after T0 (or the trigger); mean and
             least-squares linear trend removed; zero-padded with L zeros to N+L = pad-to*fs.
  amplitude  single-sided: A_k = 2|X_k|/(N+L) (|X_k|/(N+L) at 0 Hz and Nyquist), the amplitude
             of a sinusoid on bin k; f_k = k*df, df = fs/(N+L)
  power      P_k = A_k^2 (N+L)/N  (eq 4.1: undoes the loss from padding)   [unit^2]
  PSD        S_k = P_k/df         (eq 4.2)                                  [unit^2/Hz]
  transfer   10 log10(S_column / S_reference)  (eq 4.3)                     [dB]
  band       power = sum of P_k over bins with low <= f_k <= high; tf_db = 10 log10 of the ratio of
             band powers
  peak       sample of greatest magnitude in the raw window; time after window start; latency =
             peak time minus the reference column's peak time (Tables 4.1-4.2)
  trigger    window starts at the first sample (at or after --start) where GRF.csv's column rises
             above the threshold (thesis: vertical GRF > 10 N)
OUT.csv: frequency_hz, <column>_psd per signal, <column>_tf_db per non-reference signal.
)";

struct SpectralOptions {
  std::string input;
  std::string out;
  double start_s = 0;
  double window_s = 0.1;
  double pad_to_s = 0.5;
  std::string trigger;  // GRF.csv:column
  double threshold = 10;
  std::string reference;
  std::string bands = "2-14,16-26";
  std::string summary;
  CLI::Option* start_option = nullptr;
};

struct SignalResult {
  std::string name;
  ks::Spectrum spectrum;
  ks::Peak peak;
};

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.9g}", v);
}

// library errors (std::invalid_argument) re-thrown as runtime errors about `where`
template <class F>
auto about(const std::string& where, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
}

// time at which the trigger column first rises above the threshold at or after from_s
double trigger_time(const std::string& spec, double threshold, std::optional<double> from_s) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw std::runtime_error("--trigger '" + spec + "': expected FILE.csv:COLUMN");
  const std::string path = spec.substr(0, colon), name = spec.substr(colon + 1);
  const ks::CsvTable force = ks::read_csv_table(path);
  ks::uniform_sampling_rate_hz(force);
  const std::vector<double>& f = force.column(name);
  const std::size_t from = from_s ? ks::first_row_at_or_after(force, *from_s) : 0;
  try {
    return force.columns[0][ks::first_rise_above(f, threshold, from)];
  } catch (const std::invalid_argument&) {
    throw std::runtime_error(fmt::format("{}: column '{}' never rises above the threshold {} after t = {} s",
                                         path, name, threshold, force.columns[0][from]));
  }
}

void run_spectral(const SpectralOptions& o) {
  // input, sampling rate, bands
  const ks::CsvTable table = ks::read_csv_table(o.input);
  const double fs = ks::uniform_sampling_rate_hz(table);
  std::vector<ks::Band> bands;
  try {
    bands = ks::parse_bands(o.bands);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("--") + e.what());
  }
  const bool have_start = o.start_option && o.start_option->count() > 0;
  if (!have_start && o.trigger.empty())
    throw std::runtime_error("spectral: give --start T0, --trigger GRF.csv:column, or both");
  std::optional<std::size_t> reference;
  if (!o.reference.empty()) {
    reference = table.column_index(o.reference);
    if (*reference == 0) throw std::runtime_error("--reference: 'time' is not a signal");
  }

  // window start: the trigger (searched from --start) or --start itself
  std::optional<double> trigger_s;
  if (!o.trigger.empty())
    trigger_s = trigger_time(o.trigger, o.threshold, have_start ? std::optional<double>(o.start_s) : std::nullopt);
  const double start_s = trigger_s ? *trigger_s : o.start_s;
  const std::size_t start = ks::first_row_at_or_after(table, start_s);

  // window and padding lengths
  ks::SpectralWindow window;
  window.window_s = o.window_s;
  window.padded_s = o.pad_to_s;
  const std::size_t n = about("--window", [&] { return ks::samples_in(o.window_s, fs); });
  const std::size_t m = about("--pad-to", [&] { return ks::samples_in(o.pad_to_s, fs); });
  if (m < n)
    throw std::runtime_error(fmt::format("--pad-to {} s is shorter than --window {} s", o.pad_to_s, o.window_s));
  if (start + n > table.rows())
    throw std::runtime_error(fmt::format(
        "{}:{}: a window of {} s ({} samples) from t = {} s runs past the last row (t = {} s)",
        o.input, table.row_line.back(), o.window_s, n, table.columns[0][start], table.columns[0].back()));

  // spectrum and peak of every signal column
  std::vector<SignalResult> results;
  for (std::size_t j = 1; j < table.columns.size(); ++j) {
    const std::string where = o.input + ": column '" + table.names[j] + "'";
    SignalResult r;
    r.name = table.names[j];
    r.spectrum = about(where, [&] { return ks::window_power_spectrum(table.columns[j], fs, start, window); });
    r.peak = ks::find_peak(ks::extract_window(table.columns[j], start, n), fs);
    results.push_back(std::move(r));
  }
  const SignalResult* ref = reference ? &results[*reference - 1] : nullptr;

  // OUT.csv: frequency, PSDs, transfer functions
  std::ostringstream out;
  out << "frequency_hz";
  for (const auto& r : results) out << ',' << r.name << "_psd";
  std::vector<std::vector<double>> transfer(results.size());
  for (std::size_t j = 0; j < results.size(); ++j) {
    if (!ref || &results[j] == ref) continue;
    transfer[j] = ks::transfer_function_db(results[j].spectrum, ref->spectrum);
    out << ',' << results[j].name << "_tf_db";
  }
  out << '\n';
  const ks::Spectrum& grid = results.front().spectrum;
  for (std::size_t k = 0; k < grid.frequency_hz.size(); ++k) {
    out << number(grid.frequency_hz[k]);
    for (const auto& r : results) out << ',' << number(r.spectrum.psd[k]);
    for (const auto& t : transfer)
      if (!t.empty()) out << ',' << number(t[k]);
    out << '\n';
  }
  kanegen::write_file_atomically(o.out, out.str());

  // summary: header, peaks, bands (printed, and as JSON with --summary)
  nlohmann::json summary = {
      {"input", o.input},
      {"sampling_rate_hz", fs},
      {"start_time_s", table.columns[0][start]},
      {"window_s", o.window_s},
      {"window_samples", n},
      {"padded_s", o.pad_to_s},
      {"padded_samples", m},
      {"frequency_step_hz", grid.frequency_step_hz},
      {"detrend", "least_squares"},
      {"reference", ref ? nlohmann::json(ref->name) : nlohmann::json(nullptr)},
      {"trigger", trigger_s ? nlohmann::json{{"source", o.trigger}, {"threshold", o.threshold}, {"time_s", *trigger_s}}
                            : nlohmann::json(nullptr)},
      {"signals", nlohmann::json::array()}};
  fmt::print("{}: {} signals, fs {:g} Hz, window {:g} s ({} samples) from t = {:g} s{}, padded to {} samples, df {:g} Hz\n",
             o.input, results.size(), fs, o.window_s, n, table.columns[0][start],
             trigger_s ? fmt::format(" (trigger {} > {:g})", o.trigger, o.threshold) : std::string(),
             m, grid.frequency_step_hz);
  fmt::print("\n{:<24} {:>14} {:>12} {:>12}\n", "signal", "peak", "peak_time_s", "latency_s");
  for (const auto& r : results)
    fmt::print("{:<24} {:>14.6g} {:>12.4f} {:>12}\n", r.name, r.peak.value, r.peak.time_s,
               ref ? fmt::format("{:.4f}", ks::peak_latency_s(r.peak, ref->peak)) : "-");
  fmt::print("\n{:<24} {:>10} {:>14} {:>14} {:>14} {:>9} {:>9}\n", "signal", "band_hz", "power", "mean_psd",
             "peak_psd", "peak_hz", "tf_db");
  for (const auto& r : results) {
    nlohmann::json signal = {{"name", r.name},
                             {"peak", {{"value", r.peak.value}, {"time_s", r.peak.time_s}}},
                             {"bands", nlohmann::json::array()}};
    if (ref) signal["peak"]["latency_s"] = ks::peak_latency_s(r.peak, ref->peak);
    for (const ks::Band& band : bands) {
      const ks::BandSummary b = about("--bands", [&] { return ks::band_summary(r.spectrum, band); });
      const bool with_tf = ref && &r != ref;
      const double tf = with_tf ? ks::band_transfer_db(r.spectrum, ref->spectrum, band) : NAN;
      fmt::print("{:<24} {:>10} {:>14.6g} {:>14.6g} {:>14.6g} {:>9g} {:>9}\n", r.name,
                 fmt::format("{:g}-{:g}", band.low_hz, band.high_hz), b.power, b.mean_psd, b.peak_psd,
                 b.peak_frequency_hz, with_tf ? fmt::format("{:.2f}", tf) : "-");
      nlohmann::json jb = {{"low_hz", band.low_hz}, {"high_hz", band.high_hz}, {"bins", b.bins},
                           {"power", b.power}, {"mean_psd", b.mean_psd}, {"peak_psd", b.peak_psd},
                           {"peak_frequency_hz", b.peak_frequency_hz}};
      if (with_tf) {
        jb["tf_db"] = tf;
        jb["mean_tf_db"] = ks::mean_band_transfer_db(r.spectrum, ref->spectrum, band);
      }
      signal["bands"].push_back(jb);
    }
    summary["signals"].push_back(signal);
  }
  if (!o.summary.empty()) kanegen::write_file_atomically(o.summary, summary.dump(2) + "\n");
}

}  // namespace

void add_spectral_command(CLI::App& app) {
  auto o = std::make_shared<SpectralOptions>();
  CLI::App* cmd = app.add_subcommand(
      "spectral", "power spectra, transfer functions (dB), band summaries and peaks of a CSV's signals");
  cmd->add_option("input", o->input, "time-series CSV: header row, `time` (s) first")->required();
  o->start_option = cmd->add_option("--start", o->start_s,
                                    "window start T0 (s); with --trigger, where the trigger search starts");
  cmd->add_option("--window", o->window_s, "window length after the start (s)")->capture_default_str();
  cmd->add_option("--pad-to", o->pad_to_s, "total length after zero padding (s)")->capture_default_str();
  cmd->add_option("--out", o->out, "output CSV: frequency_hz, <column>_psd..., <column>_tf_db...")->required();
  cmd->add_option("--trigger", o->trigger, "GRF.csv:column whose first rise above --threshold starts the window");
  cmd->add_option("--threshold", o->threshold, "trigger threshold, in the trigger column's unit (N)")
      ->capture_default_str();
  cmd->add_option("--reference", o->reference, "column the transfer functions and latencies are relative to");
  cmd->add_option("--bands", o->bands, "frequency bands LOW-HIGH[,LOW-HIGH...] (Hz) to summarise")
      ->capture_default_str();
  cmd->add_option("--summary", o->summary, "also write the peaks and band summary to this JSON file");
  cmd->footer(conventions_help);
  cmd->callback([o] { run_spectral(*o); });
}

}  // namespace kanegen::cli
