// kanegen fit: synthetic recordings of simulations (synthetic.h)
#include "kanegen/fit/synthetic.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "kanegen/signal/butterworth.h"
#include "kanegen/simulate/table_reader.h"

namespace kanegen::fit {
namespace {

using simulate::detail::Table;

// column c of the time series at time t, linear between samples (t within the samples)
double at_time(const simulate::SimulationResult& r, std::size_t c, double t) {
  const auto it = std::lower_bound(r.rows.begin(), r.rows.end(), t,
                                   [](const std::vector<double>& row, double x) { return row[0] < x; });
  if (it == r.rows.begin()) return (*it)[c];
  if (it == r.rows.end()) return r.rows.back()[c];
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double w = (t - a[0]) / (b[0] - a[0]);
  return a[c] + w * (b[c] - a[c]);
}

}  // namespace

SynthesisSpec read_synthesis(const std::string& path) {
  const simulate::ScenarioFile f = simulate::ScenarioFile::load(path, "kanegen.synthesis/1");
  const Table root(f.root(), "synthesis");
  root.only({"description", "seed", "time_zero_s", "channel"});
  SynthesisSpec s;
  const double seed = root.number_or("seed", 1);
  if (!(seed >= 0) || seed != std::floor(seed) || seed > 4294967295.0) root.error("seed", "seed must be a whole number >= 0");
  s.seed = static_cast<unsigned>(seed);
  s.time_zero = root.number_or("time_zero_s", 0.0);
  for (const simulate::Value& v : root.need("channel").items) {
    Table t(v, fmt::format("channel '{}'", v.entry_name()));
    if (v.entry_name().empty()) t.error("name", "a [[channel]] needs a name");
    t.only({"name", "column", "unit", "rate_hz", "noise", "cutoff_hz"});
    SyntheticChannel c{v.entry_name(), t.string("column"), t.string_or("unit", ""), t.number_or("rate_hz", 1000),
                       t.number_or("noise", 0), t.number_or("cutoff_hz", 0)};
    if (!(c.rate_hz > 0)) t.error("rate_hz", "rate_hz must be > 0");
    if (!(c.noise >= 0)) t.error("noise", "noise (a standard deviation) must be >= 0");
    if (!(c.cutoff_hz >= 0) || (c.cutoff_hz > 0 && c.cutoff_hz >= c.rate_hz / 2))
      t.error("cutoff_hz", "cutoff_hz must be 0 (no filter) or between 0 and half of rate_hz");
    s.channels.push_back(c);
  }
  return s;
}

data::Recording synthesize_recording(const simulate::SimulationResult& r, const SynthesisSpec& s,
                                     const std::string& name) {
  if (r.rows.size() < 2) throw std::invalid_argument("synthesize_recording: the simulation has fewer than 2 samples");
  data::Recording rec;
  rec.name = name;
  const double t_first = r.rows.front()[0], t_last = r.rows.back()[0];
  std::mt19937_64 rng(s.seed);
  for (const SyntheticChannel& c : s.channels) {
    const auto col = std::find(r.columns.begin(), r.columns.end(), c.column);
    if (col == r.columns.end()) throw std::invalid_argument(fmt::format("synthesis: no column '{}'", c.column));
    const std::size_t ic = static_cast<std::size_t>(col - r.columns.begin());
    data::RecordingChannel ch;
    ch.name = c.name;
    ch.unit = c.unit;
    ch.rate_hz = c.rate_hz;
    std::normal_distribution<double> noise(0.0, 1.0);
    for (long k = 0;; ++k) {
      const double t = t_first + k / c.rate_hz;
      if (t > t_last + 1e-12) break;
      ch.t.push_back(t + s.time_zero);
      ch.v.push_back(at_time(r, ic, t) + c.noise * noise(rng));
    }
    std::string step = fmt::format("synthesized from simulation column '{}' at {} Hz, noise sd {}", c.column, c.rate_hz, c.noise);
    if (c.cutoff_hz > 0 && ch.v.size() >= 16) {
      ch.v = signal::butterworth_lowpass_zero_lag(ch.v, c.rate_hz, c.cutoff_hz);
      step += fmt::format(", 4th-order zero-lag Butterworth low-pass {} Hz", c.cutoff_hz);
    }
    ch.provenance.file = "simulation";
    ch.provenance.column = c.column;
    ch.provenance.steps.push_back(step);
    rec.channels.push_back(std::move(ch));
  }
  if (std::isfinite(r.first_touchdown_s)) rec.events["touchdown"] = r.first_touchdown_s + s.time_zero;
  if (r.taken_off) rec.events["takeoff"] = r.first_touchdown_s + r.contact_time_s + s.time_zero;
  return rec;
}

}  // namespace kanegen::fit
