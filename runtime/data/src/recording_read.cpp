#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "kanegen/data/recording_io.h"
#include "number_text.h"
#include "toml_fields.h"

namespace kanegen::data {

namespace {

namespace tf = toml_fields;

[[noreturn]] void fail_csv(const std::string& file, std::size_t line, std::size_t col, const std::string& what) {
  throw DataError(file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
}

struct Field {
  std::string text;
  std::size_t column = 1;  // 1-based column of its first character
};

// comma-separated fields; a field in double quotes may hold commas and doubled quotes
std::vector<Field> split_csv(const std::string& line) {
  std::vector<Field> out;
  std::size_t i = 0;
  while (true) {
    Field f{"", i + 1};
    if (i < line.size() && line[i] == '"') {
      for (++i; i < line.size(); ++i) {
        if (line[i] != '"') f.text += line[i];
        else if (i + 1 < line.size() && line[i + 1] == '"') f.text += line[++i];
        else break;
      }
      ++i;
      while (i < line.size() && line[i] != ',') ++i;
    } else {
      while (i < line.size() && line[i] != ',') f.text += line[i++];
    }
    out.push_back(std::move(f));
    if (i >= line.size()) break;
    ++i;
  }
  return out;
}

// the columns of one samples CSV: names (after time) and values
struct Samples {
  std::vector<std::string> names;
  std::vector<double> t;
  std::vector<std::vector<double>> columns;  // (names) x (rows)
};

Samples read_samples(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot open the samples file");
  Samples s;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto fields = split_csv(line);
    if (s.names.empty() && number == 1) {
      if (fields.front().text != "time") fail_csv(path, 1, 1, "the first column should be 'time'");
      for (std::size_t k = 1; k < fields.size(); ++k) s.names.push_back(fields[k].text);
      s.columns.resize(s.names.size());
      continue;
    }
    if (fields.size() != s.names.size() + 1)
      fail_csv(path, number, 1, "row has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(s.names.size() + 1));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      double x = 0;
      if (!number_text::parse(fields[k].text, x)) fail_csv(path, number, fields[k].column, "'" + fields[k].text + "' is not a number");
      if (k == 0 && !s.t.empty() && !(x > s.t.back())) fail_csv(path, number, 1, "time does not increase");
      (k == 0 ? s.t : s.columns[k - 1]).push_back(x);
    }
  }
  if (number == 0) fail_csv(path, 1, 1, "empty samples file (no header)");
  return s;
}

Subject read_subject(const std::string& file, const toml::table& root) {
  Subject s;
  const toml::node* n = root.get("subject");
  if (!n) return s;
  if (!n->is_table()) tf::fail(file, n->source(), "'subject' should be a table");
  const auto& t = *n->as_table();
  tf::only_keys(file, t, {"id", "mass_kg", "height_m"});
  s.id = tf::string_of(file, t, "id", false).value_or("");
  s.mass_kg = tf::number_of(file, t, "mass_kg", false);
  s.height_m = tf::number_of(file, t, "height_m", false);
  return s;
}

std::map<std::string, double> read_events(const std::string& file, const toml::table& root) {
  std::map<std::string, double> events;
  const toml::node* n = root.get("events");
  if (!n) return events;
  if (!n->is_table()) tf::fail(file, n->source(), "'events' should be a table of name = time (s)");
  for (const auto& [k, v] : *n->as_table()) events[std::string(k.str())] = tf::number_of(file, v, "event '" + std::string(k.str()) + "'");
  return events;
}

// one [[channel]] entry without its samples, and the CSV holding them
struct Listed {
  RecordingChannel channel;
  std::string csv;
  toml::source_region where;
};

Listed read_listed(const std::string& file, const toml::node& n) {
  if (!n.is_table()) tf::fail(file, n.source(), "each [[channel]] should be a table");
  const auto& t = *n.as_table();
  tf::only_keys(file, t, {"name", "unit", "rate_hz", "file", "source_file", "source_column", "processing"});
  Listed l;
  l.where = t.source();
  l.channel.name = *tf::string_of(file, t, "name", true);
  l.channel.unit = tf::string_of(file, t, "unit", false).value_or("");
  l.channel.rate_hz = *tf::number_of(file, t, "rate_hz", true);
  l.csv = *tf::string_of(file, t, "file", true);
  l.channel.provenance.file = tf::string_of(file, t, "source_file", false).value_or("");
  l.channel.provenance.column = tf::string_of(file, t, "source_column", false).value_or("");
  l.channel.provenance.steps = tf::strings_of(file, t, "processing");
  if (l.csv.empty() || l.csv.find('/') != std::string::npos || l.csv.find("..") != std::string::npos)
    tf::fail(file, t.source(), "channel '" + l.channel.name + "': 'file' should name a CSV in the recording's directory");
  return l;
}

// copies the samples of l.channel out of its CSV
void fill_samples(const std::string& file, Listed& l, const Samples& s, const std::string& csv_path) {
  for (std::size_t k = 0; k < s.names.size(); ++k)
    if (s.names[k] == l.channel.name) {
      l.channel.t = s.t;
      l.channel.v = s.columns[k];
      return;
    }
  tf::fail(file, l.where, "channel '" + l.channel.name + "' is not a column of " + csv_path);
}

}  // namespace

Recording read_recording(const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / "recording.toml").string();
  const toml::table root = tf::load(file);
  tf::only_keys(file, root, {"format", "name", "subject", "events", "channel"});
  const auto format = tf::string_of(file, root, "format", true);
  if (*format != "kanegen.recording/1")
    tf::fail(file, root.get("format")->source(), "format '" + *format + "' is not kanegen.recording/1");
  Recording r;
  r.name = tf::string_of(file, root, "name", false).value_or("");
  r.subject = read_subject(file, root);
  r.events = read_events(file, root);

  const toml::node* list = root.get("channel");
  if (list && !list->is_array_of_tables()) tf::fail(file, list->source(), "'channel' should be an array of tables ([[channel]])");
  std::map<std::string, Samples> csvs;
  std::set<std::string> names;
  if (list)
    for (const auto& n : *list->as_array()) {
      Listed l = read_listed(file, n);
      if (!names.insert(l.channel.name).second) tf::fail(file, l.where, "channel name '" + l.channel.name + "' repeats");
      const std::string csv_path = (std::filesystem::path(dir) / l.csv).string();
      if (!csvs.count(l.csv)) csvs.emplace(l.csv, read_samples(csv_path));
      fill_samples(file, l, csvs.at(l.csv), csv_path);
      r.channels.push_back(std::move(l.channel));
    }
  return r;
}

}  // namespace kanegen::data
