#include "kanegen/data/joint_angles.h"

#include <cmath>

namespace kanegen::data {

double signed_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

double hip_flexion(const Eigen::Vector2d& neck, const Eigen::Vector2d& hip, const Eigen::Vector2d& knee) {
  return signed_angle(hip - neck, knee - hip);
}

double knee_flexion(const Eigen::Vector2d& hip, const Eigen::Vector2d& knee, const Eigen::Vector2d& ankle) {
  return -signed_angle(knee - hip, ankle - knee);
}

namespace {

// forward direction of the sole: the MTP -> ankle line turned clockwise by pi - theta_rf
Eigen::Vector2d sole_direction(const Eigen::Vector2d& ankle, const Eigen::Vector2d& mtp, double rear_foot_angle) {
  const Eigen::Vector2d a = ankle - mtp;
  const double phi = std::atan2(a.y(), a.x()) - (M_PI - rear_foot_angle);
  return {std::cos(phi), std::sin(phi)};
}

}  // namespace

double ankle_plantar_flexion(const Eigen::Vector2d& knee, const Eigen::Vector2d& ankle, const Eigen::Vector2d& mtp,
                             double rear_foot_angle) {
  return signed_angle(sole_direction(ankle, mtp, rear_foot_angle), knee - ankle) - M_PI / 2;
}

double mtp_angle(const Eigen::Vector2d& ankle, const Eigen::Vector2d& mtp, const Eigen::Vector2d& toe, double rear_foot_angle) {
  return signed_angle(toe - mtp, sole_direction(ankle, mtp, rear_foot_angle));
}

double shoulder_flexion(const Eigen::Vector2d& hip, const Eigen::Vector2d& shoulder, const Eigen::Vector2d& elbow) {
  return signed_angle(hip - shoulder, elbow - shoulder);
}

double elbow_flexion(const Eigen::Vector2d& shoulder, const Eigen::Vector2d& elbow, const Eigen::Vector2d& wrist) {
  return signed_angle(elbow - shoulder, wrist - elbow);
}

double trunk_orientation(const Eigen::Vector2d& hip, const Eigen::Vector2d& neck) {
  const Eigen::Vector2d d = neck - hip;
  return std::atan2(d.y(), d.x());
}

namespace {

using Track2 = std::vector<Eigen::Vector2d>;

// one side's six angles at every sample, from its joint-centre tracks and the neck
std::vector<std::vector<double>> side_angles(const Recording& r, const std::string& s, const SagittalFrame& f, double rf) {
  const auto t = [&](const std::string& joint) { return sagittal_track(r, joint + "_jc_" + s, f); };
  const Track2 neck = sagittal_track(r, "neck_jc", f), toe = t("toe"), mtp = t("mtp"), ankle = t("ankle"), knee = t("knee"),
               hip = t("hip"), shoulder = t("shoulder"), elbow = t("elbow"), wrist = t("wrist");
  std::vector<std::vector<double>> a(6, std::vector<double>(neck.size()));
  for (std::size_t i = 0; i < neck.size(); ++i) {
    a[0][i] = hip_flexion(neck[i], hip[i], knee[i]);
    a[1][i] = knee_flexion(hip[i], knee[i], ankle[i]);
    a[2][i] = ankle_plantar_flexion(knee[i], ankle[i], mtp[i], rf);
    a[3][i] = mtp_angle(ankle[i], mtp[i], toe[i], rf);
    a[4][i] = shoulder_flexion(hip[i], shoulder[i], elbow[i]);
    a[5][i] = elbow_flexion(shoulder[i], elbow[i], wrist[i]);
  }
  return a;
}

}  // namespace

std::vector<std::string> add_sagittal_angles(Recording& r, const SagittalFrame& frame, double rear_foot_angle) {
  static const char* names[6] = {"hip_flexion", "knee_flexion", "ankle_plantar_flexion", "mtp_angle", "shoulder_flexion", "elbow_flexion"};
  const RecordingChannel grid = r.channel("neck_jc.x");
  const auto right = side_angles(r, "r", frame, rear_foot_angle), left = side_angles(r, "l", frame, rear_foot_angle);
  const std::string how = "sagittal joint angle from projected joint centres (docs/recordings.md), rear-foot angle " +
                          std::to_string(rear_foot_angle) + " rad";
  std::vector<std::string> added;
  for (int k = 0; k < 6; ++k) {
    std::vector<double> mean(right[k].size());
    for (std::size_t i = 0; i < mean.size(); ++i) mean[i] = 0.5 * (right[k][i] + left[k][i]);
    r.put(derived_channel(grid, std::string(names[k]) + "_r", "rad", right[k], how));
    r.put(derived_channel(grid, std::string(names[k]) + "_l", "rad", left[k], how));
    r.put(derived_channel(grid, names[k], "rad", std::move(mean), how + "; mean of right and left"));
    added.insert(added.end(), {std::string(names[k]), std::string(names[k]) + "_r", std::string(names[k]) + "_l"});
  }
  const Track2 hr = sagittal_track(r, "hip_jc_r", frame), hl = sagittal_track(r, "hip_jc_l", frame), neck = sagittal_track(r, "neck_jc", frame);
  std::vector<double> trunk(neck.size());
  for (std::size_t i = 0; i < trunk.size(); ++i) trunk[i] = trunk_orientation(0.5 * (hr[i] + hl[i]), neck[i]);
  r.put(derived_channel(grid, "trunk_orientation", "rad", std::move(trunk),
                        "trunk orientation: hip-centre midpoint -> neck centre from the horizontal, anticlockwise"));
  added.push_back("trunk_orientation");
  return added;
}

}  // namespace kanegen::data
