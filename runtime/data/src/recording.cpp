#include "kanegen/data/recording.h"

namespace kanegen::data {

namespace {

// the first up to 30 channel names, for messages
std::string some_names(const std::vector<RecordingChannel>& channels) {
  std::string there;
  for (std::size_t i = 0; i < channels.size() && i < 30; ++i) there += (i ? ", " : "") + channels[i].name;
  if (channels.size() > 30) there += ", ... (" + std::to_string(channels.size()) + " in all)";
  return there;
}

}  // namespace

bool Recording::has(const std::string& channel_name) const {
  for (const auto& c : channels)
    if (c.name == channel_name) return true;
  return false;
}

const RecordingChannel& Recording::channel(const std::string& channel_name) const {
  for (const auto& c : channels)
    if (c.name == channel_name) return c;
  throw DataError("recording " + name + ": no channel '" + channel_name + "' (channels: " + some_names(channels) + ")");
}

RecordingChannel& Recording::channel(const std::string& channel_name) {
  return const_cast<RecordingChannel&>(static_cast<const Recording&>(*this).channel(channel_name));
}

RecordingChannel& Recording::put(RecordingChannel c) {
  for (auto& old : channels)
    if (old.name == c.name) return old = std::move(c);
  channels.push_back(std::move(c));
  return channels.back();
}

double Recording::event(const std::string& event_name) const {
  const auto it = events.find(event_name);
  if (it == events.end()) throw DataError("recording " + name + ": no event '" + event_name + "'");
  return it->second;
}

std::vector<RecordingChannel> recording_channels(const ChannelTable& table) {
  std::vector<RecordingChannel> out;
  out.reserve(table.channels.size());
  for (const auto& c : table.channels) {
    RecordingChannel r{c.name, c.unit, c.rate_hz, c.t, c.v, {}};
    const auto colon = c.source.find(": ");
    r.provenance.file = colon == std::string::npos ? c.source : c.source.substr(0, colon);
    if (colon != std::string::npos) r.provenance.column = c.source.substr(colon + 2);
    out.push_back(std::move(r));
  }
  return out;
}

RecordingChannel derived_channel(const RecordingChannel& like, const std::string& name,
                                 const std::string& unit, std::vector<double> v, const std::string& step) {
  if (v.size() != like.t.size())
    throw DataError("channel " + name + ": " + std::to_string(v.size()) + " values for " +
                    std::to_string(like.t.size()) + " times");
  RecordingChannel c{name, unit, like.rate_hz, like.t, std::move(v), {}};
  c.provenance.steps.push_back(step);
  return c;
}

}  // namespace kanegen::data
