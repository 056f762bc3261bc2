#include <filesystem>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "kanegen/atomic_file.h"
#include "kanegen/data/recording_io.h"
#include "number_text.h"

namespace kanegen::data {

namespace {

// channels sharing one time grid and the CSV file that holds them
struct Grid {
  std::string file;
  const std::vector<double>* t = nullptr;
  std::vector<const RecordingChannel*> channels;
};

bool same_times(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i]) || std::signbit(a[i]) != std::signbit(b[i])) return false;
  return true;
}

// a TOML basic string: quotes, backslashes and control characters escaped
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') out += {'\\', static_cast<char>(c)};
    else if (c < 0x20 || c == 0x7f) out += fmt::format("\\u{:04X}", c);
    else out += static_cast<char>(c);
  }
  return out + "\"";
}

// a CSV field: quoted (with doubled quotes) when it holds a comma, quote, CR/LF or edge blanks
std::string csv_field(const std::string& s) {
  const bool plain = s.find_first_of(",\"\r\n") == std::string::npos && !s.empty() && s.front() != ' ' && s.back() != ' ';
  if (plain) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// file name of a grid of rate `rate_hz`, unique among `used`
std::string grid_file(double rate_hz, std::set<std::string>& used) {
  const std::string stem = rate_hz > 0 ? fmt::format("samples_{}hz", rate_hz) : "samples_irregular";
  std::string name = stem + ".csv";
  for (int k = 2; used.count(name); ++k) name = fmt::format("{}_{}.csv", stem, k);
  used.insert(name);
  return name;
}

// the channels grouped by identical sample times, in order of first appearance
std::vector<Grid> grids_of(const Recording& r) {
  std::vector<Grid> grids;
  std::set<std::string> names, files;
  for (const auto& c : r.channels) {
    if (c.t.size() != c.v.size())
      throw DataError(fmt::format("recording {}: channel '{}' has {} times and {} values", r.name, c.name, c.t.size(), c.v.size()));
    if (!names.insert(c.name).second) throw DataError(fmt::format("recording {}: channel name '{}' repeats", r.name, c.name));
    Grid* home = nullptr;
    for (auto& g : grids)
      if (g.channels.front()->rate_hz == c.rate_hz && same_times(*g.t, c.t)) home = &g;
    if (!home) home = &grids.emplace_back(Grid{grid_file(c.rate_hz, files), &c.t, {}});
    home->channels.push_back(&c);
  }
  return grids;
}

std::string grid_csv(const Grid& g) {
  std::string out = "time";
  for (const auto* c : g.channels) out += "," + csv_field(c->name);
  out += "\n";
  for (std::size_t i = 0; i < g.t->size(); ++i) {
    out += number_text::format((*g.t)[i]);
    for (const auto* c : g.channels) out += "," + number_text::format(c->v[i]);
    out += "\n";
  }
  return out;
}

std::string channel_toml(const RecordingChannel& c, const std::string& file) {
  std::string out = "\n[[channel]]\n";
  out += "name = " + toml_string(c.name) + "\n";
  out += "unit = " + toml_string(c.unit) + "\n";
  out += "rate_hz = " + number_text::format_toml_float(c.rate_hz) + "\n";
  out += "file = " + toml_string(file) + "\n";
  out += "source_file = " + toml_string(c.provenance.file) + "\n";
  out += "source_column = " + toml_string(c.provenance.column) + "\n";
  out += "processing = [";
  for (std::size_t i = 0; i < c.provenance.steps.size(); ++i)
    out += std::string(i ? ",\n  " : "\n  ") + toml_string(c.provenance.steps[i]);
  out += c.provenance.steps.empty() ? "]\n" : ",\n]\n";
  return out;
}

std::string recording_toml(const Recording& r, const std::vector<Grid>& grids) {
  std::string out = "# kanegen recording (docs/recordings.md); samples in the CSV files named below\n";
  out += "format = \"kanegen.recording/1\"\n";
  out += "name = " + toml_string(r.name) + "\n\n[subject]\n";
  out += "id = " + toml_string(r.subject.id) + "\n";
  if (r.subject.mass_kg) out += "mass_kg = " + number_text::format_toml_float(*r.subject.mass_kg) + "\n";
  if (r.subject.height_m) out += "height_m = " + number_text::format_toml_float(*r.subject.height_m) + "\n";
  out += "\n[events]\n";
  for (const auto& [name, time] : r.events) out += toml_string(name) + " = " + number_text::format_toml_float(time) + "\n";
  // channels in recording order, each naming its grid's file
  for (const auto& c : r.channels)
    for (const auto& g : grids)
      for (const auto* member : g.channels)
        if (member == &c) out += channel_toml(c, g.file);
  return out;
}

}  // namespace

void write_recording(const Recording& recording, const std::string& dir) {
  const auto grids = grids_of(recording);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw DataError(dir + ": cannot create the directory: " + ec.message());
  try {
    for (const auto& g : grids) write_file_atomically((std::filesystem::path(dir) / g.file).string(), grid_csv(g));
    write_file_atomically((std::filesystem::path(dir) / "recording.toml").string(), recording_toml(recording, grids));
  } catch (const std::runtime_error& e) {
    throw DataError(e.what());
  }
}

}  // namespace kanegen::data
