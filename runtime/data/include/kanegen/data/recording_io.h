// A recording on disk: a directory holding
//   recording.toml     format tag, trial name, [subject] (id, mass_kg, height_m), [events]
//                      (name = time in s) and one [[channel]] table per channel: name, unit,
//                      rate_hz, file (the CSV holding it), source_file, source_column,
//                      processing (the steps applied, in order);
//   samples_<rate>hz.csv one CSV per sampling grid (channels with identical sample times share
//                      one): a header "time,<name>,..." then one row per sample. Channels whose
//                      times are not uniform go to samples_irregular.csv; a second grid with the
//                      same rate gets "_2", "_3" appended.
// Numbers are written as the shortest decimal that reads back to the same double (up to 17
// significant digits), NaN as "nan", infinities as "inf"/"-inf": writing and reading back is
// lossless. docs/recordings.md describes the format.
#ifndef KANEGEN_DATA_RECORDING_IO_H
#define KANEGEN_DATA_RECORDING_IO_H

#include <string>

#include "kanegen/data/recording.h"

namespace kanegen::data {

// writes `recording` into directory `dir` (created if missing): the CSVs first, recording.toml
// last, each to a temporary file renamed over the target, so a reader never sees a partial file.
// Throws DataError when a channel's t and v differ in length, names repeat, or a file cannot be
// written.
void write_recording(const Recording& recording, const std::string& dir);

// reads the recording in `dir` (dir/recording.toml and the CSVs it names). Throws DataError
// "file:line:col: what" for TOML syntax errors (toml++'s message), missing or mistyped keys,
// repeated channel names, a CSV that lacks a listed channel, a field that is not a number, a
// row with the wrong number of fields, or a time that does not increase.
Recording read_recording(const std::string& dir);

}  // namespace kanegen::data

#endif
