#include "kanegen/data/channel_table.h"

namespace kanegen::data {

bool ChannelTable::has(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return true;
  return false;
}

const Channel& ChannelTable::channel(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return c;
  // name up to 40 of the channels there are, so the message stays readable
  std::string there;
  for (std::size_t i = 0; i < channels.size() && i < 40; ++i)
    there += (i ? ", " : "") + channels[i].name;
  if (channels.size() > 40) there += ", ... (" + std::to_string(channels.size()) + " in all)";
  throw DataError(source + ": no channel '" + name + "' (channels: " + there + ")");
}

const std::string* ChannelTable::meta(const std::string& key) const {
  for (const auto& kv : metadata)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

}  // namespace kanegen::data
