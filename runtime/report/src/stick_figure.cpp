#include "kanegen/report/stick_figure.h"

namespace kanegen::report {

std::vector<StickPoint> stick_points(const CsvColumns& ts) {
  std::vector<StickPoint> points;
  const std::string prefix = "point_", x_suffix = "_x_m";
  for (const std::string& n : ts.names) {
    if (n.rfind(prefix, 0) != 0 || n.size() <= prefix.size() + x_suffix.size()) continue;
    if (n.compare(n.size() - x_suffix.size(), x_suffix.size(), x_suffix) != 0) continue;
    const std::string id = n.substr(prefix.size(), n.size() - prefix.size() - x_suffix.size());
    const std::size_t cut = id.find('_');
    const std::vector<double>* y = ts.find(prefix + id + "_y_m");
    if (cut == std::string::npos || cut == 0 || cut + 1 == id.size() || !y) continue;
    points.push_back({id.substr(0, cut), id.substr(cut + 1), *ts.find(n), *y});
  }
  return points;
}

}  // namespace kanegen::report
