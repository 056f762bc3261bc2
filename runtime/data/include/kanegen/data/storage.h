// OpenSim storage files (.mot, .sto): a header ended by a line "endheader", a line of column
// labels (time first), then one row of numbers per sample. Header forms read:
//   version 1 and later: an optional name line, then key=value lines (version, nRows, nColumns,
//     inDegrees, DataType, ...) and free text;
//   version 0: a name line, then "datacolumns N", "datarows N", "range a b".
// Labels are tab separated (blank separated when the line has no tab); values are separated by
// any run of tabs or spaces. "nan" is read as a missing value (NaN).
#ifndef KANEGEN_DATA_STORAGE_H
#define KANEGEN_DATA_STORAGE_H

#include <istream>
#include <string>
#include <vector>

#include "kanegen/data/channel_table.h"
#include "kanegen/data/recording.h"

namespace kanegen::data {

// one channel per column after time, named by its label. metadata holds the header entries
// (key=value pairs, "name" for the name line, datacolumns/datarows of version 0). Units:
// with inDegrees in the header, columns ending _tx/_ty/_tz are "m" and the others "deg"
// (inDegrees=yes) or "rad" (no); without it, OpenSim force names get "N" (..._vx/_vy/_vz,
// ..._force_x/y/z), "m" (..._px/_py/_pz) and "N m" (..._torque_..., ..._mx/_my/_mz); other columns
// "". rate_hz is 1/dt when the times are uniform, else 0.
// Throws DataError "source:line: what" when: there is no endheader line; no label line follows
// it, its first label is not "time", or a label repeats; nColumns (datacolumns) differs from the
// number of labels; a row has a different number of values from the labels, a value that is
// not a number, or a time that does not increase; nRows (datarows) differs from the rows there
// are (the error is placed on the nRows line and gives both counts).
ChannelTable parse_storage(std::istream& in, const std::string& source);

// parse_storage of a file; DataError when it cannot be opened
ChannelTable read_storage(const std::string& path);

// an OpenSim motion file (version 1 header: the file's stem as name, nRows, nColumns) of channels
// sharing one time grid, tab separated, numbers the shortest decimal that reads back to the same
// double. in_degrees: channels in "rad" are written in degrees and the header says inDegrees=yes,
// as OpenSim's inverse kinematics writes angles; otherwise the values as they are and no inDegrees
// (as a force file). Written atomically. Throws DataError when channels is empty or a channel's times
// differ from the first's.
std::string format_storage(const std::vector<const RecordingChannel*>& channels, bool in_degrees,
                           const std::string& name);
void write_storage(const std::vector<const RecordingChannel*>& channels, bool in_degrees, const std::string& path);

// a recording as a lab's OpenSim files in dir (created): one motion file per time grid and kind,
// the angles (unit "rad") in degrees as "<name>_ik_<rate>hz.mot", the other channels as
// "<name>_<rate>hz.mot" (a second grid of the same rate and kind adds "_2", ...), in channel
// order. The events, subject and provenance are not written (a motion file has no place for
// them). Returns the paths written.
std::vector<std::string> write_opensim_motions(const Recording& recording, const std::string& dir);

}  // namespace kanegen::data

#endif
