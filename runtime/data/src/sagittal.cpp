#include "kanegen/data/sagittal.h"

namespace kanegen::data {

Eigen::Vector2d project_sagittal(const Eigen::Vector3d& p, const SagittalFrame& frame) {
  return {frame.anterior_sign * p[frame.anterior_axis], frame.vertical_sign * p[frame.vertical_axis]};
}

std::vector<Eigen::Vector3d> point_track(const Recording& r, const std::string& base) {
  const auto& x = r.channel(base + ".x");
  const auto& y = r.channel(base + ".y");
  const auto& z = r.channel(base + ".z");
  if (y.t != x.t || z.t != x.t) throw DataError("recording " + r.name + ": the coordinates of '" + base + "' are on different time grids");
  std::vector<Eigen::Vector3d> p(x.v.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = {x.v[i], y.v[i], z.v[i]};
  return p;
}

std::vector<Eigen::Vector2d> sagittal_track(const Recording& r, const std::string& base, const SagittalFrame& frame) {
  const auto p = point_track(r, base);
  std::vector<Eigen::Vector2d> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = project_sagittal(p[i], frame);
  return out;
}

void put_point_track(Recording& r, const std::string& base, const std::string& unit, const std::vector<Eigen::Vector3d>& p,
                     const RecordingChannel& like, const std::string& step) {
  const RecordingChannel grid = like;  // `like` may be replaced below
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) v[i] = p[i][k];
    r.put(derived_channel(grid, base + "." + "xyz"[k], unit, std::move(v), step));
  }
}

void add_sagittal_projection(Recording& r, const std::string& base, const SagittalFrame& frame) {
  const auto q = sagittal_track(r, base, frame);
  const RecordingChannel grid = r.channel(base + ".x");
  const std::string step = "sagittal projection of " + base + " (anterior = axis " + std::to_string(frame.anterior_axis) +
                           ", vertical = axis " + std::to_string(frame.vertical_axis) + ")";
  std::vector<double> ap(q.size()), vert(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) ap[i] = q[i].x(), vert[i] = q[i].y();
  r.put(derived_channel(grid, base + ".ap", grid.unit, std::move(ap), step));
  r.put(derived_channel(grid, base + ".vert", grid.unit, std::move(vert), step));
}

}  // namespace kanegen::data
