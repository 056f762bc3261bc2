// Sagittal joint angles from projected joint centres (thesis §7.3.1, projection method), in the
// anatomical conventions of the drop-jump model (models/drop_jump/data/joints.toml), radians.
// Points are (anterior, vertical), viewed from the right, angles anticlockwise positive:
//   hip flexion      the thigh (hip -> knee) against the trunk line continued (neck -> hip):
//                    0 in line, > 0 thigh forward (the thesis' knee-hip-neck angle, rigid trunk);
//   knee flexion     the shank (knee -> ankle) against the thigh (hip -> knee): 0 straight,
//                    > 0 flexed;
//   ankle plantar    the shank (ankle -> knee) against the sole, minus pi/2: 0 with the sole
//   flexion          perpendicular to the shank, > 0 plantar flexed. The sole is the MTP -> ankle
//                    line turned by the rear-foot angle theta_rf (the model's thetarfoot: the
//                    MTP -> ankle line lies theta_rf above the sole);
//   MTP angle        the sole against the forefoot (MTP -> toe): 0 in line, < 0 heel raised;
//   shoulder flexion the upper arm (shoulder -> elbow) against the trunk line (shoulder -> hip):
//                    0 arm along the trunk, > 0 forward (the thesis' hip-shoulder-elbow angle);
//   elbow flexion    the forearm (elbow -> wrist) against the upper arm: 0 straight, > 0 flexed;
//   trunk            the hip -> neck line from the horizontal, anticlockwise (pi/2 upright,
//                    below pi/2 leaning forward), the model's trunk orientation.
#ifndef KANEGEN_DATA_JOINT_ANGLES_H
#define KANEGEN_DATA_JOINT_ANGLES_H

#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/data/recording.h"
#include "kanegen/data/sagittal.h"

namespace kanegen::data {

// the model's rear-foot angle thetarfoot (rad), models/drop_jump/data/joints.toml
inline constexpr double kModelRearFootAngle = 0.888189;

// anticlockwise angle (rad, in (-pi, pi]) that turns direction a (2) onto direction b (2)
double signed_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// each argument a sagittal point (2); results in rad
double hip_flexion(const Eigen::Vector2d& neck, const Eigen::Vector2d& hip, const Eigen::Vector2d& knee);
double knee_flexion(const Eigen::Vector2d& hip, const Eigen::Vector2d& knee, const Eigen::Vector2d& ankle);
double ankle_plantar_flexion(const Eigen::Vector2d& knee, const Eigen::Vector2d& ankle, const Eigen::Vector2d& mtp,
                             double rear_foot_angle = kModelRearFootAngle);
double mtp_angle(const Eigen::Vector2d& ankle, const Eigen::Vector2d& mtp, const Eigen::Vector2d& toe,
                 double rear_foot_angle = kModelRearFootAngle);
double shoulder_flexion(const Eigen::Vector2d& hip, const Eigen::Vector2d& shoulder, const Eigen::Vector2d& elbow);
double elbow_flexion(const Eigen::Vector2d& shoulder, const Eigen::Vector2d& elbow, const Eigen::Vector2d& wrist);
double trunk_orientation(const Eigen::Vector2d& hip, const Eigen::Vector2d& neck);

// from the joint-centre tracks of opencap_joint_centres: adds channels (rad) "hip_flexion",
// "knee_flexion", "ankle_plantar_flexion", "mtp_angle", "shoulder_flexion", "elbow_flexion" (the
// mean of left and right, as the thesis averages the sides for its one-legged model), the same
// with "_r" / "_l" appended, and "trunk_orientation" (hip -> neck, the hip being the midpoint of
// the two hip centres). Returns the names added.
std::vector<std::string> add_sagittal_angles(Recording& r, const SagittalFrame& frame,
                                             double rear_foot_angle = kModelRearFootAngle);

}  // namespace kanegen::data

#endif
