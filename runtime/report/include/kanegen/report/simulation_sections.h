// kanegen report: the sections of one simulation, as `kanegen run` leaves it (summary.json,
// timeseries.csv) or as a match leaves each trial (the same, and comparison.csv: each compared
// channel simulated and recorded).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kanegen/data/recording.h"
#include "kanegen/report/csv_columns.h"
#include "kanegen/report/document.h"

namespace kanegen::report {

struct SimulationFolder {
  std::string dir;
  CsvColumns timeseries;                 // time first
  Json summary;                          // null without summary.json
  std::optional<CsvColumns> comparison;  // time first, then <channel>_simulated, <channel>_recorded
  std::optional<data::Recording> recording;  // drawn beside the simulation (recorded_figure.h)
  std::string recording_dir;
};

// dir's timeseries.csv, and its summary.json and comparison.csv when they are there
SimulationFolder read_simulation_folder(const std::string& dir);

// f with the recording in rec_dir (docs/recordings.md); data::DataError "file:line:col: what" from it
void add_recording(SimulationFolder& f, const std::string& rec_dir);

// the channels of a comparison: each <channel> with both <channel>_simulated and
// <channel>_recorded, in the file's order
std::vector<std::string> compared_channels(const CsvColumns& comparison);

// touchdown and take-off from a summary (first_touchdown_s, takeoff_s), those it has
std::vector<Event> simulation_events(const Json& summary);

// the summary's numbers, the time histories by group (recorded beside simulated where compared),
// peak tables of deformations and accelerations, and the stick figure of the point_<chain>_<name>
// columns (stick_figure.h; at most 300 frames), with f's recording's points and its events where it
// has one (recorded_figure.h); ids start with id_prefix, titles with title_prefix
std::vector<Json> simulation_sections(const SimulationFolder& f, const std::string& id_prefix,
                                      const std::string& title_prefix);

}  // namespace kanegen::report
