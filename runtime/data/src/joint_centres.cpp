#include "kanegen/data/joint_centres.h"

#include <cmath>

#include <Eigen/Geometry>

#include "kanegen/data/sagittal.h"

namespace kanegen::data {

Eigen::Vector3d midpoint(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return 0.5 * (a + b); }

Eigen::Vector3d neck_centre_roosen(const Eigen::Vector3d& c7, const Eigen::Vector3d& manubrium) {
  return c7 + (manubrium - c7) / 8.0;
}

HipCentres hip_centres_davis(const Eigen::Vector3d& left_asis, const Eigen::Vector3d& right_asis,
                             const Eigen::Vector3d& left_psis, const Eigen::Vector3d& right_psis,
                             double leg_length_m, double marker_radius_m) {
  // pelvis frame
  const Eigen::Vector3d origin = midpoint(left_asis, right_asis);
  const Eigen::Vector3d y = (left_asis - right_asis).normalized();
  const Eigen::Vector3d back = origin - midpoint(left_psis, right_psis);
  const Eigen::Vector3d x = (back - back.dot(y) * y).normalized();
  const Eigen::Vector3d z = x.cross(y);
  // Davis' regression in that frame
  const double theta = 0.5, beta = 0.314, a = (left_asis - right_asis).norm();
  const double c = 0.115 * leg_length_m - 0.0153, xdis = 0.1288 * leg_length_m - 0.04856;
  const double hx = c * std::cos(theta) * std::sin(beta) - (xdis + marker_radius_m) * std::cos(beta);
  const double hy = c * std::sin(theta) - a / 2;
  const double hz = -(xdis + marker_radius_m) * std::sin(beta) - c * std::cos(theta) * std::cos(beta);
  return {origin + hx * x - hy * y + hz * z, origin + hx * x + hy * y + hz * z};
}

namespace {

// the OpenCap names of one side's markers (the set mixes "r_", "r.", "R_" and "L_", "L.")
struct SideNames {
  std::string suffix, toe, mtp, heel, ankle, mankle, knee, mknee, asis, shoulder, elbow_lat, elbow_med, wrist_r, wrist_u;
};

SideNames side_names(bool right) {
  if (right)
    return {"r", "r_toe", "r_5meta", "r_calc", "r_ankle", "r_mankle", "r_knee", "r_mknee", "r.ASIS",
            "R_Shoulder", "R_elbow_lat", "R_elbow_med", "R_wrist_radius", "R_wrist_ulna"};
  return {"l", "L_toe", "L_5meta", "L_calc", "L_ankle", "L_mankle", "L_knee", "L_mknee", "L.ASIS",
          "L_Shoulder", "L_elbow_lat", "L_elbow_med", "L_wrist_radius", "L_wrist_ulna"};
}

using Track = std::vector<Eigen::Vector3d>;

Track mid_track(const Track& a, const Track& b) {
  Track m(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) m[i] = midpoint(a[i], b[i]);
  return m;
}

// midpoint of the lateral and medial markers when the medial one is recorded, else the lateral
// one: in the sagittal projection the two differ only by the medio-lateral half-distance
Track pair_or_lateral(const Recording& r, const std::string& lateral, const std::string& medial, std::string& rule) {
  if (r.has(medial + ".x")) {
    rule = "midpoint of " + lateral + " and " + medial;
    return mid_track(point_track(r, lateral), point_track(r, medial));
  }
  rule = lateral + " (no " + medial + " marker: lateral marker taken)";
  return point_track(r, lateral);
}

// the single-marker and marker-pair centres of one side
void add_side(Recording& r, const SideNames& s, const RecordingChannel& grid, std::vector<std::string>& added) {
  const auto put = [&](const std::string& joint, const Track& p, const std::string& rule) {
    const std::string name = joint + "_jc_" + s.suffix;
    put_point_track(r, name, grid.unit, p, grid, "joint centre: " + rule);
    added.push_back(name);
  };
  std::string rule;
  put("toe", point_track(r, s.toe), s.toe + " marker");
  put("mtp", point_track(r, s.mtp), s.mtp + " marker (the set has no 1st-MTP marker)");
  put("heel", point_track(r, s.heel), s.heel + " marker");
  auto ankle = pair_or_lateral(r, s.ankle, s.mankle, rule);
  put("ankle", ankle, rule);
  auto knee = pair_or_lateral(r, s.knee, s.mknee, rule);
  put("knee", knee, rule);
  put("shoulder", point_track(r, s.shoulder), s.shoulder + " marker (acromion; the set has no anterior/posterior shoulder markers)");
  put("elbow", mid_track(point_track(r, s.elbow_lat), point_track(r, s.elbow_med)), "midpoint of " + s.elbow_lat + " and " + s.elbow_med);
  put("wrist", mid_track(point_track(r, s.wrist_r), point_track(r, s.wrist_u)), "midpoint of " + s.wrist_r + " and " + s.wrist_u);
}

}  // namespace

std::vector<std::string> opencap_joint_centres(Recording& r, const OpenCapJointCentreOptions& options) {
  if (!(options.leg_length_m > 0)) throw DataError("recording " + r.name + ": Davis' hip centres need a leg length > 0");
  const RecordingChannel grid = r.channel("C7.x");
  std::vector<std::string> added;
  add_side(r, side_names(true), grid, added);
  add_side(r, side_names(false), grid, added);

  // hips (Davis) and neck (Roosen)
  const Track la = point_track(r, "L.ASIS"), ra = point_track(r, "r.ASIS");
  const Track lp = point_track(r, "L.PSIS"), rp = point_track(r, "r.PSIS");
  Track hl(la.size()), hr(la.size()), neck(la.size());
  const Track c7 = point_track(r, "C7"), sternum = mid_track(point_track(r, "R_Sternum"), point_track(r, "L_Sternum"));
  for (std::size_t i = 0; i < la.size(); ++i) {
    const auto h = hip_centres_davis(la[i], ra[i], lp[i], rp[i], options.leg_length_m, options.marker_radius_m);
    hl[i] = h.left, hr[i] = h.right;
    neck[i] = neck_centre_roosen(c7[i], sternum[i]);
  }
  const std::string davis = "joint centre: Davis et al. (1991) from r/L.ASIS, r/L.PSIS, leg length " + std::to_string(options.leg_length_m) + " m";
  put_point_track(r, "hip_jc_r", grid.unit, hr, grid, davis);
  put_point_track(r, "hip_jc_l", grid.unit, hl, grid, davis);
  put_point_track(r, "neck_jc", grid.unit, neck, grid,
                  "joint centre: 1/8 of the way from C7 to the manubrium (midpoint of R_Sternum, L_Sternum), Roosen (2007)");
  added.insert(added.end(), {"hip_jc_r", "hip_jc_l", "neck_jc"});
  return added;
}

double leg_length_opencap(const Recording& r, std::size_t first, std::size_t last) {
  double sum = 0;
  std::size_t n = 0;
  for (const bool right : {true, false}) {
    const auto s = side_names(right);
    std::string rule;
    const Track asis = point_track(r, s.asis), ankle = pair_or_lateral(r, s.ankle, s.mankle, rule);
    for (std::size_t i = first; i < last && i < asis.size(); ++i) {
      const double d = (asis[i] - ankle[i]).norm();
      if (std::isfinite(d)) sum += d, ++n;
    }
  }
  if (n == 0) throw DataError("recording " + r.name + ": no samples to measure the leg length from");
  return sum / static_cast<double>(n);
}

}  // namespace kanegen::data
