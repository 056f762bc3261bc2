#include "kanegen/report/spectral_sections.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "kanegen/report/csv_columns.h"

namespace kanegen::report {
namespace {

bool has_frequency_header(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  return line.rfind("frequency_hz,", 0) == 0;
}

bool all_positive(const CsvColumns& c) {
  for (std::size_t i = 1; i < c.columns.size(); ++i)
    for (double v : c.columns[i])
      if (!(v > 0)) return false;
  return true;
}

}  // namespace

std::vector<Json> spectral_sections(const std::string& dir, const std::string& id) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".csv" && has_frequency_header(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  Json items = Json::array();
  for (const auto& p : files) {
    const CsvColumns c = read_csv_columns(p.string());
    std::vector<Series> series;
    for (std::size_t i = 1; i < c.names.size(); ++i) series.push_back({c.names[i], c.columns[i]});
    items.push_back(plot_item(p.filename().string(), "", "frequency (Hz)", c.columns[0], series, {}, all_positive(c)));
  }
  if (items.empty()) return {};
  return {section(id + "spectra", "Spectra", items)};
}

}  // namespace kanegen::report
