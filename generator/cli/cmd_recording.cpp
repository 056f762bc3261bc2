// kanegen recording import|show|summary: recorded files (.trc, .mot/.sto, C3D) and a processing
// plan into a recording directory (docs/recordings.md), what a recording holds, and a drop jump's
// events, jump heights, touchdown velocity and posture.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "kanegen/data/c3d.h"
#include "kanegen/data/jump_height.h"
#include "kanegen/data/processing.h"
#include "kanegen/data/recording_io.h"
#include "kanegen/data/sagittal.h"
#include "kanegen/data/storage.h"
#include "kanegen/data/trc.h"
#include "state.h"

namespace kanegen::cli {

namespace fs = std::filesystem;
using data::DataError;
using data::Recording;
using data::RecordingChannel;

namespace {

// runs f; a DataError is printed as the library gives it (file:line, byte offset) and exits 1
template <class F>
void reporting_data_errors(F&& f) {
  try {
    f();
  } catch (const DataError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    throw CLI::RuntimeError(1);
  }
}

// ---- import ----

struct ImportOpts {
  std::string out, trc, c3d, plan, name, subject;
  std::vector<std::string> mot, events;
  double mass = NAN, height = NAN;
};

// adds the channels of `table`; a name already read from another file is an error
void put_table(Recording& r, const data::ChannelTable& table) {
  for (auto& c : data::recording_channels(table)) {
    if (r.has(c.name))
      throw DataError(fmt::format("{}: channel '{}' was already read from {}", table.source, c.name, r.channel(c.name).provenance.file));
    r.put(std::move(c));
  }
}

std::string default_name(const ImportOpts& o) {
  const std::string& first = !o.trc.empty() ? o.trc : !o.mot.empty() ? o.mot.front() : o.c3d;
  return fs::path(first).stem().string();
}

Recording imported(const ImportOpts& o) {
  if (o.trc.empty() && o.mot.empty() && o.c3d.empty()) throw DataError("recording import: give at least one of --trc, --mot, --c3d");
  Recording r;
  r.name = o.name.empty() ? default_name(o) : o.name;
  r.subject.id = o.subject;
  if (!std::isnan(o.mass)) r.subject.mass_kg = o.mass;
  if (!std::isnan(o.height)) r.subject.height_m = o.height;
  if (!o.trc.empty()) put_table(r, data::read_trc(o.trc));
  for (const auto& m : o.mot) put_table(r, data::read_storage(m));
  if (!o.c3d.empty()) put_table(r, data::read_c3d(o.c3d).table);
  for (const auto& e : o.events) {  // the lab's own marks (e.g. from a video or its event file)
    const auto [name, t] = name_and_number("--event", e, "a time in seconds", true);
    r.events[name] = t;
  }
  return r;
}

// `p` without a trailing separator
fs::path without_trailing_slash(fs::path p) {
  p = p.lexically_normal();
  return p.filename().empty() ? p.parent_path() : p;
}

// writes r into a fresh directory beside `dir` and renames it into place, replacing an earlier
// recording there; refuses to replace a directory that is neither empty nor a recording
void write_replacing(const Recording& r, const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir) && !(fs::is_directory(dir) && (fs::is_empty(dir) || fs::exists(dir / "recording.toml"))))
    throw DataError(dir.string() + ": exists and is not a recording directory; not replaced");
  if (!dir.parent_path().empty()) fs::create_directories(dir.parent_path(), ec);
  const std::string pid = std::to_string(::getpid());
  fs::path fresh = dir, old = dir;
  fresh += ".new-" + pid;
  old += ".old-" + pid;
  fs::remove_all(fresh, ec);
  try {
    data::write_recording(r, fresh.string());
    if (fs::exists(dir)) fs::rename(dir, old);
    fs::rename(fresh, dir);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(fresh, ec);
    throw DataError(dir.string() + ": cannot write the recording: " + e.code().message());
  } catch (...) {
    fs::remove_all(fresh, ec);
    throw;
  }
  fs::remove_all(old, ec);
}

void run_import(const ImportOpts& o) {
  Recording r = imported(o);
  std::vector<std::string> log;
  if (!o.plan.empty()) log = data::apply_processing(r, data::read_processing_plan(o.plan));
  const fs::path dir = without_trailing_slash(o.out);
  write_replacing(r, dir);
  for (const auto& line : log) std::fprintf(stderr, "%s\n", line.c_str());
  std::fprintf(stderr, "%s: %zu channels, %zu events; wrote %s\n", r.name.c_str(), r.channels.size(), r.events.size(),
               dir.string().c_str());
}

void add_import(CLI::App& parent) {
  auto o = std::make_shared<ImportOpts>();
  CLI::App* cmd = parent.add_subcommand("import", "read .trc, .mot/.sto and C3D files, apply a processing plan, write a recording");
  cmd->add_option("-o,--out", o->out, "recording directory to write")->required();
  cmd->add_option("--trc", o->trc, "OpenSim marker file (.trc)");
  cmd->add_option("--mot", o->mot, "OpenSim storage files (.mot, .sto)");
  cmd->add_option("--c3d", o->c3d, "C3D file (points, analog channels, force platforms)");
  cmd->add_option("--event", o->events, "NAME=SECONDS: an event the lab marked (before the plan; its steps may replace it)");
  cmd->add_option("--plan", o->plan, "processing plan (TOML list of [[step]], docs/recordings.md)");
  cmd->add_option("--mass", o->mass, "subject's body mass (kg)");
  cmd->add_option("--height", o->height, "subject's stature (m)");
  cmd->add_option("--name", o->name, "trial name (default: the first file's stem)");
  cmd->add_option("--subject", o->subject, "subject id");
  cmd->callback([o]() { reporting_data_errors([&] { run_import(*o); }); });
}

// ---- show ----

std::string provenance_line(const RecordingChannel& c) {
  std::string line = c.provenance.file.empty() ? "derived" : c.provenance.file;
  if (!c.provenance.column.empty()) line += ": " + c.provenance.column;
  for (const auto& s : c.provenance.steps) line += " | " + s;
  return line;
}

void print_header(const Recording& r) {
  std::printf("recording %s\n", r.name.c_str());
  std::printf("subject   id %s, mass %s, height %s\n", r.subject.id.empty() ? "-" : r.subject.id.c_str(),
              r.subject.mass_kg ? fmt::format("{} kg", *r.subject.mass_kg).c_str() : "-",
              r.subject.height_m ? fmt::format("{} m", *r.subject.height_m).c_str() : "-");
  std::printf("events   ");
  if (r.events.empty()) std::printf(" none");
  for (const auto& [name, t] : r.events) std::printf(" %s %g s", name.c_str(), t);
  std::printf("\nchannels  %zu\n", r.channels.size());
}

void run_show(const std::string& dir) {
  const Recording r = data::read_recording(dir);
  print_header(r);
  std::printf("%-28s %-6s %9s %8s %10s %10s  provenance\n", "name", "unit", "rate Hz", "samples", "t0 s", "t1 s");
  for (const auto& c : r.channels) {
    const double t0 = c.t.empty() ? NAN : c.t.front(), t1 = c.t.empty() ? NAN : c.t.back();
    std::printf("%-28s %-6s %9g %8zu %10.4f %10.4f  %s\n", c.name.c_str(), c.unit.empty() ? "-" : c.unit.c_str(), c.rate_hz,
                c.t.size(), t0, t1, provenance_line(c).c_str());
  }
}

void add_show(CLI::App& parent) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = parent.add_subcommand("show", "print a recording's subject, events and channels with their provenance");
  cmd->add_option("RECDIR", *dir, "recording directory")->required();
  cmd->callback([dir]() { reporting_data_errors([&] { run_show(*dir); }); });
}

// ---- summary ----

struct SummaryOpts {
  std::string dir, weighing;
  std::vector<std::string> weighing_force;
  bool json = false;
};

// first sample of c at or after time_s (to a millionth of a sample interval)
std::size_t sample_at(const RecordingChannel& c, double time_s) {
  const double tol = c.rate_hz > 0 ? 1e-6 / c.rate_hz : 1e-12;
  const auto it = std::lower_bound(c.t.begin(), c.t.end(), time_s - tol);
  if (it == c.t.end()) throw DataError(fmt::format("channel '{}' ends before {} s", c.name, time_s));
  return static_cast<std::size_t>(it - c.t.begin());
}

// mean of the summed channels `force` of the standing recording in `dir`, divided by g (kg)
double weighed_mass(const std::string& dir, const std::vector<std::string>& force) {
  const Recording s = data::read_recording(dir);
  std::vector<double> sum(s.channel(force.front()).v.size(), 0.0);
  for (const auto& name : force) {
    const auto& v = s.channel(name).v;
    if (v.size() != sum.size()) throw DataError(dir + ": weighing channel '" + name + "' has another length");
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += v[i];
  }
  double total = 0;
  for (const double f : sum) total += f;
  return total / static_cast<double>(sum.size()) / data::kGravity;
}

// mean sagittal track of the four pelvis markers (anterior, vertical), the mass centre's stand-in
std::vector<Eigen::Vector2d> pelvis_track(const Recording& r) {
  std::vector<Eigen::Vector2d> p;
  for (const char* m : {"r.ASIS", "L.ASIS", "r.PSIS", "L.PSIS"}) {
    const auto q = data::sagittal_track(r, m, data::opensim_sagittal_frame());
    if (p.empty()) p.assign(q.size(), Eigen::Vector2d::Zero());
    for (std::size_t i = 0; i < q.size(); ++i) p[i] += q[i] / 4;
  }
  return p;
}

// least-squares slope of v against t over samples [first, last]
double slope(const std::vector<double>& t, const std::vector<double>& v, std::size_t first, std::size_t last) {
  double st = 0, sv = 0, stt = 0, stv = 0;
  const double n = static_cast<double>(last - first + 1);
  for (std::size_t i = first; i <= last; ++i) st += t[i], sv += v[i], stt += t[i] * t[i], stv += t[i] * v[i];
  return (n * stv - st * sv) / (n * stt - st * st);
}

// pelvis velocity (anterior, vertical; m/s) at touchdown time td: over the 0.1 s of flight before
// it, a straight line fitted to the anterior coordinate and a free-fall parabola (g fixed) to the
// vertical one, the latter carried on to td at -g. Also returns the sample the fit ends at.
struct TouchdownVelocity {
  double anterior = 0, vertical_at_last = 0, vertical = 0;
  std::size_t last = 0;
};

TouchdownVelocity pelvis_touchdown_velocity(const Recording& r, double td) {
  const auto& grid = r.channel("r.ASIS.y");
  const std::size_t i = sample_at(grid, td);
  if (i < 3) throw DataError("recording " + r.name + ": fewer than 3 marker samples before touchdown");
  const std::size_t last = i - 1, first = sample_at(grid, grid.t[last] - 0.1);
  const auto p = pelvis_track(r);
  std::vector<double> x(p.size()), y(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) x[k] = p[k][0], y[k] = p[k][1];
  TouchdownVelocity v;
  v.last = last;
  v.anterior = slope(grid.t, x, first, last);
  v.vertical_at_last = data::flight_velocity_fit(grid.t, y, first, last);
  v.vertical = v.vertical_at_last - data::kGravity * (td - grid.t[last]);
  return v;
}

// the angle channels at touchdown (deg), named as the summary reports them
nlohmann::json touchdown_angles(const Recording& r, double td) {
  const std::pair<const char*, const char*> names[] = {{"hip", "hip_flexion"},           {"knee", "knee_flexion"},
                                                       {"ankle", "ankle_plantar_flexion"}, {"shoulder", "shoulder_flexion"},
                                                       {"elbow", "elbow_flexion"},       {"trunk", "trunk_orientation"}};
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, channel] : names) {
    const auto& c = r.channel(channel);
    out[key] = c.v.at(sample_at(c, td)) * 180 / M_PI;
  }
  return out;
}

struct Impulse {
  double mass_kg = 0;
  std::string mass_from;
};

Impulse impulse_mass(const Recording& r, const SummaryOpts& o) {
  if (o.weighing.empty()) return {*r.subject.mass_kg, "subject mass"};
  return {weighed_mass(o.weighing, o.weighing_force), "mean vertical force of " + o.weighing + " / g"};
}

// events, contact and flight times, peak force and both jump heights
nlohmann::json event_summary(const Recording& r, const SummaryOpts& o, const TouchdownVelocity& v) {
  const double td = r.event("touchdown"), to = r.event("takeoff"), landing = r.event("landing"), mass = *r.subject.mass_kg;
  const auto& f = r.channel("grf_vertical");
  const std::size_t i_td = sample_at(f, td), i_to = sample_at(f, to);
  const double peak = *std::max_element(f.v.begin() + static_cast<std::ptrdiff_t>(i_td), f.v.begin() + static_cast<std::ptrdiff_t>(i_to));
  if (i_td == 0) throw DataError("recording " + r.name + ": touchdown at the first force sample");
  const Impulse m = impulse_mass(r, o);
  // the impulse runs from the last flight sample, where the pelvis fit gives the velocity
  const double v_to = data::velocity_from_impulse(f.t, f.v, i_td - 1, i_to, m.mass_kg, v.vertical_at_last);
  return {{"touchdown_s", td}, {"takeoff_s", to}, {"landing_s", landing}, {"contact_time_s", to - td},
          {"flight_time_s", landing - to}, {"jump_height_flight_m", data::jump_height_from_flight_time(landing - to)},
          {"takeoff_velocity_m_s", v_to}, {"jump_height_takeoff_velocity_m", data::jump_height_from_takeoff_velocity(v_to)},
          {"impulse_mass_kg", m.mass_kg}, {"impulse_mass_from", m.mass_from}, {"peak_vertical_grf_n", peak},
          {"peak_vertical_grf_bw", peak / (mass * data::kGravity)}};
}

nlohmann::json summary_of(const Recording& r, const SummaryOpts& o) {
  if (!r.subject.mass_kg) throw DataError("recording " + r.name + ": no subject mass (import it with --mass)");
  const double td = r.event("touchdown");
  const auto v = pelvis_touchdown_velocity(r, td);
  nlohmann::json j = {{"name", r.name}, {"subject", r.subject.id}, {"mass_kg", *r.subject.mass_kg}};
  j.update(event_summary(r, o, v));
  j["touchdown_com_velocity_m_s"] = {v.anterior, v.vertical};
  j["com_method"] =
      "pelvis markers (mean of r/L.ASIS, r/L.PSIS) as the mass centre: over the 0.1 s before touchdown a line fitted to "
      "the anterior coordinate and a free-fall parabola (g fixed) to the vertical one, carried on to touchdown";
  j["touchdown_angles_deg"] = touchdown_angles(r, td);
  return j;
}

void print_text(const nlohmann::json& j) {
  for (const auto& [key, value] : j.items()) {
    if (value.is_number()) std::printf("%-32s %.4f\n", key.c_str(), value.get<double>());
    else std::printf("%-32s %s\n", key.c_str(), value.is_string() ? value.get<std::string>().c_str() : value.dump().c_str());
  }
}

void run_summary(const SummaryOpts& o) {
  const auto j = summary_of(data::read_recording(o.dir), o);
  if (o.json) std::printf("%s\n", j.dump(1).c_str());
  else print_text(j);
}

void add_summary(CLI::App& parent) {
  auto o = std::make_shared<SummaryOpts>();
  CLI::App* cmd = parent.add_subcommand("summary", "a drop jump's events, jump heights, touchdown velocity and joint angles");
  cmd->add_option("RECDIR", o->dir, "recording made with the grf_events, joint_centres and sagittal_angles steps")->required();
  cmd->add_flag("--json", o->json, "print JSON");
  auto* w = cmd->add_option("--weighing", o->weighing,
                            "standing recording whose mean vertical force / g is the mass the impulse is divided by "
                            "(default: the subject mass)");
  cmd->add_option("--weighing-force", o->weighing_force, "vertical-force channels of the weighing recording, summed")->needs(w);
  w->needs(cmd->get_option("--weighing-force"));
  cmd->callback([o]() { reporting_data_errors([&] { run_summary(*o); }); });
}

}  // namespace

void add_recording_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("recording", "recordings: import files with processing, show one, summarise a drop jump");
  cmd->require_subcommand(1);
  add_import(*cmd);
  add_show(*cmd);
  add_summary(*cmd);
}

}  // namespace kanegen::cli
