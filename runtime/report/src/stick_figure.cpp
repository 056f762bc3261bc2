#include "kanegen/report/stick_figure.h"

#include <algorithm>
#include <limits>

namespace kanegen::report {

std::vector<double> interpolated(const std::vector<double>& t, const std::vector<double>& values, const std::vector<double>& x) {
  std::vector<double> out(x.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t k = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (t.empty() || x[i] < t.front() || x[i] > t.back()) continue;
    while (k + 1 < t.size() && t[k + 1] < x[i]) ++k;
    if (k + 1 == t.size() || t[k + 1] == t[k]) {
      out[i] = values[k];
      continue;
    }
    const double w = (x[i] - t[k]) / (t[k + 1] - t[k]);
    out[i] = (1 - w) * values[k] + w * values[k + 1];
  }
  return out;
}

std::vector<double> at_rows(const std::vector<double>& values, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (std::size_t r : rows) out.push_back(values[r]);
  return out;
}

std::vector<std::size_t> frame_rows(std::size_t n, std::size_t max_frames) {
  std::vector<std::size_t> rows;
  if (n == 0) return rows;
  const std::size_t count = std::min(n, std::max<std::size_t>(max_frames, 2));
  for (std::size_t i = 0; i < count; ++i) rows.push_back(count == 1 ? 0 : i * (n - 1) / (count - 1));
  return rows;
}

std::vector<StickPoint> stick_points(const CsvColumns& ts, const std::vector<std::size_t>& rows) {
  std::vector<StickPoint> points;
  const std::string prefix = "point_", x_suffix = "_x_m";
  for (const std::string& n : ts.names) {
    if (n.rfind(prefix, 0) != 0 || n.size() <= prefix.size() + x_suffix.size()) continue;
    if (n.compare(n.size() - x_suffix.size(), x_suffix.size(), x_suffix) != 0) continue;
    const std::string id = n.substr(prefix.size(), n.size() - prefix.size() - x_suffix.size());
    const std::size_t cut = id.find('_');
    const std::vector<double>* y = ts.find(prefix + id + "_y_m");
    if (cut == std::string::npos || cut == 0 || cut + 1 == id.size() || !y) continue;
    points.push_back({id.substr(0, cut), id.substr(cut + 1), at_rows(*ts.find(n), rows), at_rows(*y, rows)});
  }
  return points;
}

}  // namespace kanegen::report
