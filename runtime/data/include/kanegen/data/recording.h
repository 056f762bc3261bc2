// A recording: the named channels of one trial (each with unit, rate and provenance), its events
// (name -> time) and the subject's metadata. This is what processing steps read and extend and
// what matching compares a simulation with. On disk it is a directory holding recording.toml and
// one CSV per sampling grid (recording_io.h, docs/recordings.md).
#ifndef KANEGEN_DATA_RECORDING_H
#define KANEGEN_DATA_RECORDING_H

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kanegen/data/channel_table.h"

namespace kanegen::data {

// where a channel came from: the file and column it was read from (empty for a derived channel)
// and every processing step applied since, in order
struct Provenance {
  std::string file;                // e.g. "opencap_s4_DJ1_markers.trc"
  std::string column;              // e.g. "column 3 (C7 X)"
  std::vector<std::string> steps;  // e.g. "gap fill: cubic, gaps <= 3 samples; 1 gap filled"
};

// one channel of a recording; t and v have the same length n
struct RecordingChannel {
  std::string name;       // unique within the recording
  std::string unit;       // "m", "N", "rad", ...; "" unknown
  double rate_hz = 0.0;   // nominal samples per second; 0 when the times are not uniform
  std::vector<double> t;  // (n) sample times (s), strictly increasing
  std::vector<double> v;  // (n) values, NaN where missing
  Provenance provenance;
};

struct Subject {
  std::string id;                     // e.g. "opencap_s4"
  std::optional<double> mass_kg;      // body mass
  std::optional<double> height_m;     // stature
};

struct Recording {
  std::string name;                         // trial name, e.g. "s4_DJ1"
  Subject subject;
  std::map<std::string, double> events;     // event name -> time (s), e.g. "touchdown"
  std::vector<RecordingChannel> channels;   // (nchannels) in insertion order

  bool has(const std::string& channel_name) const;
  // the channel called `name`; throws DataError "recording NAME: no channel ..." naming some there are
  const RecordingChannel& channel(const std::string& channel_name) const;
  RecordingChannel& channel(const std::string& channel_name);
  // adds `c`, or replaces the channel of the same name; returns the stored channel
  RecordingChannel& put(RecordingChannel c);
  // the event's time; throws DataError when it is not there
  double event(const std::string& event_name) const;
};

// the channels of a reader's table as recording channels; provenance.file and .column are split
// from Channel::source at its first ": " (the whole source becomes the file when there is none)
std::vector<RecordingChannel> recording_channels(const ChannelTable& table);

// a new channel on the grid of `like` (same t and rate), with values v (like.t.size()) and
// provenance.steps = {step}
RecordingChannel derived_channel(const RecordingChannel& like, const std::string& name,
                                 const std::string& unit, std::vector<double> v,
                                 const std::string& step);

}  // namespace kanegen::data

#endif
