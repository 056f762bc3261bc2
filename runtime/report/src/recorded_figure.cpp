#include "kanegen/report/recorded_figure.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kanegen/data/sagittal.h"
#include "kanegen/report/channels.h"
#include "kanegen/report/stick_figure.h"

namespace kanegen::report {
namespace {

struct Centre {
  const char* chain;
  const char* name;
  const char* base;  // the recording's point
};

// the right side's joint centres, each chain in the order the simulated figure joins it
const Centre centres[] = {
    {"leg", "toe", "toe_jc_r"},   {"leg", "mtp", "mtp_jc_r"},     {"leg", "heel", "heel_jc_r"},
    {"leg", "ankle", "ankle_jc_r"}, {"leg", "knee", "knee_jc_r"}, {"leg", "hip", "hip_jc_r"},
    {"trunk", "hip", "hip_jc_r"}, {"trunk", "neck", "neck_jc"},   {"arm", "shoulder", "shoulder_jc_r"},
    {"arm", "elbow", "elbow_jc_r"}, {"arm", "wrist", "wrist_jc_r"}};

bool has_point(const data::Recording& r, const std::string& base) {
  return r.has(base + ".x") && r.has(base + ".y") && r.has(base + ".z");
}

// point base projected on the sagittal plane, interpolated at tau
StickPoint sampled(const data::Recording& r, const std::string& chain, const std::string& name,
                   const std::string& base, const std::vector<double>& tau) {
  const std::vector<Eigen::Vector2d> track = data::sagittal_track(r, base, data::opensim_sagittal_frame());
  std::vector<double> x(track.size()), y(track.size());
  for (std::size_t i = 0; i < track.size(); ++i) x[i] = track[i].x(), y[i] = track[i].y();
  const std::vector<double>& t = r.channel(base + ".x").t;
  return {chain, name, interpolated(t, x, tau), interpolated(t, y, tau)};
}

}  // namespace

std::vector<StickPoint> recording_points(const data::Recording& r, const std::vector<double>& tau) {
  std::vector<StickPoint> points;
  for (const Centre& c : centres)
    if (has_point(r, c.base)) points.push_back(sampled(r, c.chain, c.name, c.base, tau));
  if (!points.empty()) return points;
  for (const data::RecordingChannel& c : r.channels) {
    if (!ends_with(c.name, ".x") || c.unit != "m") continue;
    const std::string base = c.name.substr(0, c.name.size() - 2);
    if (has_point(r, base)) points.push_back(sampled(r, "", base, base, tau));
  }
  return points;
}

double lowest_point_x(const std::vector<StickPoint>& points, std::size_t k) {
  double x = std::numeric_limits<double>::quiet_NaN(), y = std::numeric_limits<double>::infinity();
  for (const StickPoint& p : points)
    if (k < p.y.size() && std::isfinite(p.x[k]) && std::isfinite(p.y[k]) && p.y[k] < y) x = p.x[k], y = p.y[k];
  return x;
}

RecordedFigure recorded_figure(const data::Recording& r, const std::string& source, const std::vector<double>& t,
                               const std::vector<StickPoint>& simulated_at_zero) {
  const auto td = r.events.find("touchdown");
  if (td == r.events.end())
    throw std::runtime_error(source + ": no touchdown event (the recorded figure is placed in time by it)");
  RecordedFigure f;
  f.time_shift_s = td->second;
  const double recorded_x = lowest_point_x(recording_points(r, {td->second}), 0);
  if (!std::isfinite(recorded_x))
    throw std::runtime_error(source + ": no joint centres (<joint>_jc_r.x, .y, .z) or markers (<name>.x, .y, .z in m) "
                                      "with a position at the touchdown");
  const double simulated_x = lowest_point_x(simulated_at_zero, 0);
  f.x_offset_m = std::isfinite(simulated_x) ? simulated_x - recorded_x : 0;
  std::vector<double> tau(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) tau[i] = t[i] + f.time_shift_s;
  f.points = recording_points(r, tau);
  for (StickPoint& p : f.points)
    for (double& x : p.x) x += f.x_offset_m;
  return f;
}

std::vector<Event> recorded_events(const data::Recording& r, double time_shift_s) {
  std::vector<Event> ev;
  for (const auto& [name, tau] : r.events) ev.push_back({tau - time_shift_s, "recorded " + name, true});
  return ev;
}

}  // namespace kanegen::report
