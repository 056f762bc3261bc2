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

}  // namespace

Json folder_document(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": not a folder");
  std::vector<Json> sections;
  std::string kind;
  if (has(dir, "diagnosis.json")) {
    kind = "diagnosis";
    sections = diagnosis_sections(dir);
  } else if (has(dir, "score.json")) {
    kind = "match";
    sections = match_sections(dir, "", "");
  } else if (has(dir, "timeseries.csv")) {
    kind = "simulation";
    sections = simulation_sections(read_simulation_folder(dir), "", "");
  } else {
    throw std::runtime_error(dir + ": not an output folder of kanegen run, match or diagnose "
                                   "(no diagnosis.json, score.json or timeseries.csv)");
  }
  for (Json& s : spectral_sections(dir, "")) sections.push_back(std::move(s));
  return document(kind, dir, sections);
}

std::size_t write_report(const std::string& dir, const std::string& out) {
  const std::string page = page_html(folder_document(dir));
  write_file_atomically(out, page);
  return page.size();
}

}  // namespace kanegen::report
