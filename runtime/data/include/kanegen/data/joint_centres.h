// Joint centres from markers, following thesis §7.3.1 where it defines them:
//   - a joint between a pair of markers placed across it: their midpoint (Ranson et al. 2009);
//   - hip: from the four pelvis markers (ASIS, PSIS) with the regression of Davis et al. (1991),
//     Hum Mov Sci 10:575-587, in the form used by Vicon Plug-in Gait (x_dis regression);
//   - neck: one eighth of the way from C7 to the manubrium sterni (Roosen 2007);
//   - toe and heel: single markers.
// opencap_joint_centres applies these to the OpenCap marker set; where the set lacks a marker the
// thesis uses, the rule taken instead is stated there and in docs/recordings.md.
#ifndef KANEGEN_DATA_JOINT_CENTRES_H
#define KANEGEN_DATA_JOINT_CENTRES_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/data/recording.h"

namespace kanegen::data {

// (a + b) / 2 (3)
Eigen::Vector3d midpoint(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// c7 + (manubrium - c7) / 8 (3), Roosen (2007)
Eigen::Vector3d neck_centre_roosen(const Eigen::Vector3d& c7, const Eigen::Vector3d& manubrium);

struct HipCentres {
  Eigen::Vector3d left, right;
};

// Davis et al. (1991) hip joint centres from the ASIS and PSIS markers (each 3, metres). The
// pelvis frame: origin midway between the ASISs, y from the right to the left ASIS, x anterior
// (perpendicular to y, in the plane of the ASISs and the PSIS midpoint), z = x cross y (up). With
// L the leg length (m, ASIS to medial malleolus), r the marker radius (m), a the ASIS distance:
//   C = 0.115 L - 0.0153, x_dis = 0.1288 L - 0.04856, theta = 0.5 rad, beta = 0.314 rad,
//   x = C cos(theta) sin(beta) - (x_dis + r) cos(beta)
//   y = C sin(theta) - a/2 for the right hip (< 0: to the right), its negative for the left,
//   z = -(x_dis + r) sin(beta) - C cos(theta) cos(beta).
HipCentres hip_centres_davis(const Eigen::Vector3d& left_asis, const Eigen::Vector3d& right_asis,
                             const Eigen::Vector3d& left_psis, const Eigen::Vector3d& right_psis,
                             double leg_length_m, double marker_radius_m = 0);

struct OpenCapJointCentreOptions {
  double leg_length_m = 0;     // for Davis' hip (m, > 0); leg_length_opencap() estimates it
  double marker_radius_m = 0;  // OpenCap markers are computed points on the skin: 0
};

// adds the joint-centre tracks "<joint>_jc_r" / "<joint>_jc_l" (.x .y .z) for joint in toe, mtp,
// heel, ankle, knee, hip, shoulder, elbow, wrist, and "neck_jc", from the OpenCap markers
// (C7, r/L.ASIS, r/L.PSIS, r/L_toe, r/L_5meta, r/L_calc, r/L_ankle [+ r/L_mankle], r/L_knee
// [+ r/L_mknee], R/L_Shoulder, R/L_elbow_lat + _med, R/L_wrist_radius + _ulna, R/L_Sternum).
// Returns the names of the tracks added. Throws DataError if a marker is missing.
std::vector<std::string> opencap_joint_centres(Recording& r, const OpenCapJointCentreOptions& options);

// leg length (m) for Davis' hip: the mean over samples [first, last) of the distance from each
// ASIS to the same side's ankle joint centre (medial/lateral malleolus midpoint, or the lateral
// malleolus), averaged over both legs; use a frame range where the subject stands upright
double leg_length_opencap(const Recording& r, std::size_t first, std::size_t last);

}  // namespace kanegen::data

#endif
