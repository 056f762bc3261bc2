#include <algorithm>
#include <filesystem>
#include <map>
#include <cmath>

#include <fmt/format.h>

#include "kanegen/atomic_file.h"
#include "kanegen/data/storage.h"
#include "number_text.h"

namespace kanegen::data {

std::string format_storage(const std::vector<const RecordingChannel*>& channels, bool in_degrees,
                           const std::string& name) {
  if (channels.empty()) throw DataError(name + ": a motion file needs at least one channel");
  const std::vector<double>& t = channels.front()->t;
  for (const RecordingChannel* c : channels)
    if (c->t != t) throw DataError(fmt::format("{}: channel '{}' is not on the time grid of '{}'", name, c->name,
                                               channels.front()->name));
  std::string out = fmt::format("{}\nversion=1\nnRows={}\nnColumns={}\n{}endheader\ntime", name, t.size(),
                                channels.size() + 1, in_degrees ? "inDegrees=yes\n" : "");
  for (const RecordingChannel* c : channels) out += "\t" + c->name;
  out += "\n";
  for (std::size_t i = 0; i < t.size(); ++i) {
    out += number_text::format(t[i]);
    for (const RecordingChannel* c : channels) {
      const double scale = in_degrees && c->unit == "rad" ? 180.0 / M_PI : 1.0;
      out += "\t" + number_text::format(c->v[i] * scale);
    }
    out += "\n";
  }
  return out;
}

void write_storage(const std::vector<const RecordingChannel*>& channels, bool in_degrees, const std::string& path) {
  write_file_atomically(path, format_storage(channels, in_degrees, std::filesystem::path(path).stem().string()));
}

std::vector<std::string> write_opensim_motions(const Recording& recording, const std::string& dir) {
  struct Group {
    bool angles;
    const std::vector<double>* t;
    std::vector<const RecordingChannel*> channels;
  };
  std::vector<Group> groups;
  for (const RecordingChannel& c : recording.channels) {
    const bool angles = c.unit == "rad";
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.angles == angles && *g.t == c.t; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{angles, &c.t, {}});
    g->channels.push_back(&c);
  }
  std::filesystem::create_directories(dir);
  std::vector<std::string> paths;
  std::map<std::string, int> taken;
  for (const Group& g : groups) {
    const std::string stem = fmt::format("{}{}_{}hz", recording.name, g.angles ? "_ik" : "",
                                         number_text::format(g.channels.front()->rate_hz));
    const int k = ++taken[stem];
    const std::string file = k == 1 ? stem + ".mot" : fmt::format("{}_{}.mot", stem, k);
    paths.push_back((std::filesystem::path(dir) / file).string());
    write_storage(g.channels, g.angles, paths.back());
  }
  return paths;
}

}  // namespace kanegen::data
