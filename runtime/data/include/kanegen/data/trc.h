// OpenSim marker trajectories (.trc): three header lines of file type and key/value pairs
// (DataRate, NumFrames, NumMarkers, Units, ...), a line of marker names after "Frame#" and "Time",
// a line of axis labels (X1 Y1 Z1 X2 ...), then one row per frame: frame number, time, and
// x y z of every marker. Fields are tab separated (a file without tabs is read as
// blank-separated). A blank field, a missing trailing field or "nan" is a gap: NaN.
#ifndef KANEGEN_DATA_TRC_H
#define KANEGEN_DATA_TRC_H

#include <istream>
#include <string>

#include "kanegen/data/channel_table.h"

namespace kanegen::data {

// channels "<marker>.x", "<marker>.y", "<marker>.z" for every marker in file order, in the
// file's Units, at DataRate; metadata holds the header keys (DataRate, NumFrames, ...). Throws
// DataError "source:line: what" when: line 1 does not start with PathFileType; DataRate,
// NumFrames, NumMarkers or Units is missing or not a positive number (Units non-empty); the names
// line does not hold NumMarkers names or repeats one; a row has more fields than 2 + 3
// NumMarkers, a value that is not a number, or a time that does not increase; the number of
// rows differs from NumFrames.
ChannelTable parse_trc(std::istream& in, const std::string& source);

// parse_trc of a file; DataError when it cannot be opened
ChannelTable read_trc(const std::string& path);

}  // namespace kanegen::data

#endif
