// Recordings in memory as the readers return them: a table of named channels, each one time
// series with its unit, nominal sampling rate and a note of where in the file it came from.
//
// Every reader error is a DataError whose message names the place: "file:line: what" for the
// text formats (.trc, .mot, .sto) and "file: byte N: what" for C3D.
#ifndef KANEGEN_DATA_CHANNEL_TABLE_H
#define KANEGEN_DATA_CHANNEL_TABLE_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace kanegen::data {

// the one exception type the readers throw for bad input
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// one sampled signal; t and v have the same length n
struct Channel {
  std::string name;       // unique within its table, e.g. "C7.x", "knee_angle_r", "FP1.Fz"
  std::string unit;       // as the file gives it ("m", "mm", "N", "Nmm", "rad", "deg", "s"); "" unknown
  double rate_hz = 0.0;   // nominal samples per second; 0 when the times are not uniform
  std::vector<double> t;  // (n) sample times (s), strictly increasing
  std::vector<double> v;  // (n) values; NaN where the sample is missing
  std::string source;     // where it came from, e.g. "DJ1.trc: column 3 (C7 X)"
};

// the channels of one file, in file order, plus the file's header entries
struct ChannelTable {
  std::string source;                                          // file name, for messages
  std::vector<Channel> channels;                               // (nchannels)
  std::vector<std::pair<std::string, std::string>> metadata;   // header key, value, in file order

  bool has(const std::string& name) const;
  // the channel called `name`; throws DataError listing the names there are
  const Channel& channel(const std::string& name) const;
  // value of header key `key` (first occurrence), nullptr when absent
  const std::string* meta(const std::string& key) const;
};

}  // namespace kanegen::data

#endif
