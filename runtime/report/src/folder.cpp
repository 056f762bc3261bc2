#include "kanegen/report/folder.h"

#include <filesystem>
#include <stdexcept>

#include "kanegen/atomic_file.h"
#include "kanegen/report/diagnosis_sections.h"
#include "kanegen/report/match_sections.h"
#include "kanegen/report/page.h"
#include "kanegen/report/simulation_sections.h"
#include "kanegen/report/spectral_sections.h"

namespace kanegen::report {
namespace {

bool has(const std::string& dir, const char* file) { return std::filesystem::exists(dir + "/" + file); }

Json document(const std::string& kind, const std::string& dir, const std::vector<Json>& sections) {
  const std::string name = std::filesystem::path(dir).lexically_normal().filename().string();
  return {{"title", "kanegen " + kind + ": " + (name.empty() ? dir : name)}, {"kind", kind}, {"folder", dir},
          {"sections", sections}};
}

// a run's folder with its recording, "" or "run" in recordings
SimulationFolder run_folder(const std::string& dir, const Recordings& recordings) {
  SimulationFolder f = read_simulation_folder(dir);
  for (const auto& [name, rec] : recordings) {
    if (!name.empty() && name != "run")
      throw std::runtime_error("--recording " + name + ": " + dir + " is a run's folder: name its recording run, or none");
    add_recording(f, rec);
  }
  return f;
}

}  // namespace

Json folder_document(const std::string& dir, const Recordings& recordings) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": not a folder");
  std::vector<Json> sections;
  std::string kind;
  if (has(dir, "diagnosis.json")) {
    kind = "diagnosis";
    if (!recordings.empty())
      throw std::runtime_error("--recording " + recordings.begin()->first + ": " + dir +
                               " is a diagnosis; recordings are drawn for a run's or a match's folder");
    sections = diagnosis_sections(dir);
  } else if (has(dir, "score.json")) {
    kind = "match";
    sections = match_sections(dir, "", "", recordings);
  } else if (has(dir, "timeseries.csv")) {
    kind = "simulation";
    sections = simulation_sections(run_folder(dir, recordings), "", "");
  } else {
    throw std::runtime_error(dir + ": not an output folder of kanegen run, match or diagnose "
                                   "(no diagnosis.json, score.json or timeseries.csv)");
  }
  for (Json& s : spectral_sections(dir, "")) sections.push_back(std::move(s));
  return document(kind, dir, sections);
}

std::size_t write_report(const std::string& dir, const std::string& out, const Recordings& recordings) {
  const std::string page = page_html(folder_document(dir, recordings));
  write_file_atomically(out, page);
  return page.size();
}

}  // namespace kanegen::report
