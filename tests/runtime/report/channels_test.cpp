#include "kanegen/report/channels.h"

#include <cmath>

#include <gtest/gtest.h>

namespace kanegen::report {
namespace {

TEST(Channels, GroupsByName) {
  EXPECT_EQ(group_of("grf_z_N"), Group::grf);
  EXPECT_EQ(group_of("grf_vertical_N"), Group::grf);
  EXPECT_EQ(group_of("knee_flexion_rad"), Group::joint_angles);
  EXPECT_EQ(group_of("trunk_orientation_rad"), Group::trunk);
  EXPECT_EQ(group_of("orientation_rad"), Group::trunk);
  EXPECT_EQ(group_of("trunk_rad"), Group::trunk);
  EXPECT_EQ(group_of("com_y_m"), Group::com);
  EXPECT_EQ(group_of("torque_knee_Nm"), Group::torques);
  EXPECT_EQ(group_of("def_knee_m"), Group::deformations);
  EXPECT_EQ(group_of("wob_shank_distal_m"), Group::deformations);
  EXPECT_EQ(group_of("compression_toe_m"), Group::deformations);
  EXPECT_EQ(group_of("acc_mtp_m_s2"), Group::accelerations);
  EXPECT_EQ(group_of("ke_J"), Group::energy);
  EXPECT_EQ(group_of("slip_toe_m"), Group::other);
}

TEST(Channels, ShowsAnglesInDegreesAndDeformationsInMillimetres) {
  EXPECT_DOUBLE_EQ(shown("knee_flexion_rad").scale, 180 / M_PI);
  EXPECT_EQ(shown("knee_flexion_rad").unit, "deg");
  EXPECT_EQ(shown("def_knee_m").scale, 1000);
  EXPECT_EQ(shown("def_knee_m").unit, "mm");
  EXPECT_EQ(shown("com_y_m").unit, "m");
  EXPECT_EQ(shown("com_vy_m_s").unit, "m/s");
  EXPECT_EQ(shown("acc_c7_m_s2").unit, "m/s²");
  EXPECT_EQ(shown("torque_hip_Nm").unit, "N m");
  EXPECT_EQ(shown("grf_y_N").unit, "N");
  EXPECT_EQ(shown("act_hip").unit, "");
  EXPECT_EQ(scaled({1, -2}, {3, ""}), (std::vector<double>{3, -6}));
}

}  // namespace
}  // namespace kanegen::report
