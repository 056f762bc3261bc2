#include "kanegen/report/spectral_sections.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "kanegen/report/csv_columns.h"
#include "kanegen/report/json_file.h"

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

// the rows of a `kanegen spectral --summary` file (a JSON object whose "signals" hold "bands"),
// one per signal and band: power, mean and peak PSD, the peak's frequency, the transfer function
// (dB) where there is a reference; none for any other file
Json band_rows(const std::filesystem::path& p) {
  std::ifstream f(p);
  const Json j = Json::parse(f, nullptr, false);
  Json rows = Json::array();
  if (!j.is_object() || !j.contains("signals") || !j["signals"].is_array()) return rows;
  for (const Json& s : j["signals"])
    if (s.is_object() && s.contains("bands") && s["bands"].is_array())
      for (const Json& b : s["bands"]) {
        Json band = {{"band_hz", fmt::format("{:g}-{:g}", number_at(b, "low_hz"), number_at(b, "high_hz"))}};
        rows.push_back(Json::array({cell(s, "name"), cell(band, "band_hz"), cell(b, "power"), cell(b, "mean_psd"),
                                    cell(b, "peak_psd"), cell(b, "peak_frequency_hz"), cell(b, "tf_db")}));
      }
  return rows;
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
  std::vector<std::filesystem::path> summaries;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") summaries.push_back(e.path());
  std::sort(summaries.begin(), summaries.end());
  for (const auto& p : summaries) {
    Json rows = band_rows(p);
    if (!rows.empty())
      items.push_back(table_item(p.filename().string() + ": bands",
                                 {"signal", "band (Hz)", "power", "mean PSD", "peak PSD", "peak (Hz)", "transfer (dB)"},
                                 rows));
  }
  if (items.empty()) return {};
  return {section(id + "spectra", "Spectra", items)};
}

}  // namespace kanegen::report
