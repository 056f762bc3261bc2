// passive torques (eqs 5.35-5.38 as published by Riener & Edrich 1999; Allen 2010)
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "kanegen/biomech/passive.h"

using namespace kanegen::biomech;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;
// moments (ankle, knee, hip) at anatomical angles in degrees: ankle plantar flexion, knee flexion,
// hip flexion
std::array<double, 3> moments(double pf_deg, double knee_deg, double hip_deg) {
  std::array<double, 3> m{};
  passive_moments_riener_edrich1999(pf_deg * kRad, knee_deg * kRad, hip_deg * kRad, m.data());
  return m;
}
}  // namespace

TEST(PassiveRienerEdrich1999, PublishedCoefficients) {
  // hand evaluation at (pf 10, knee 30, hip 20) degrees
  const double a = 10, k = 30, h = 20;
  EXPECT_NEAR(passive_ankle_riener_edrich1999(a, k),
              std::exp(2.1016 - 0.0843 * 10 - 0.0176 * 30) - std::exp(-7.9763 + 0.1949 * 10 + 0.0008 * 30) - 1.792,
              1e-12);
  EXPECT_NEAR(passive_knee_riener_edrich1999(a, k, h),
              std::exp(1.800 - 0.0460 * 10 - 0.0352 * 30 + 0.0217 * 20) -
                  std::exp(-3.971 - 0.0004 * 10 + 0.0495 * 30 - 0.0128 * 20) - 4.820 + std::exp(2.220 - 0.150 * 30),
              1e-12);
  EXPECT_NEAR(passive_hip_riener_edrich1999(k, h),
              std::exp(1.4655 - 0.0034 * 30 - 0.0750 * 20) - std::exp(1.3403 - 0.0226 * 30 + 0.0305 * 20) + 8.072,
              1e-12);
  EXPECT_NEAR(passive_mtp_allen2010(kPi + 0.5), 0.000025 * std::exp(11.5 * 0.5), 1e-15);
}

TEST(PassiveRienerEdrich1999, ResistsHyperextension) {
  // knee hyperextended by 10 deg: a flexing moment of tens of N m
  EXPECT_GT(moments(0, -10, 0)[1], 30.0);
  // hip hyperextended by 30 deg: a flexing moment
  EXPECT_GT(moments(0, 20, -30)[2], 30.0);
  // ankle dorsiflexed 30 deg with a straight knee: a plantar-flexing moment
  EXPECT_GT(moments(-30, 0, 0)[0], 30.0);
  // ankle plantar flexed 60 deg: a dorsiflexing moment
  EXPECT_LT(moments(60, 30, 20)[0], -20.0);
}

TEST(PassiveAllen2010, MtpResistsHeelRaise) {
  // toes dorsiflexed 80 deg from the sole line (heel raised, d = -80 deg): the inferior angle is
  // pi + 80 deg and eq 5.38 gives 0.000025 exp(11.5 * 1.396) = 230 N m on d, by hand; at 30 deg ~0
  EXPECT_NEAR(passive_mtp_moment_allen2010(-80 * kRad, MtpPassiveSide::inferior), 0.000025 * std::exp(11.5 * 80 * kRad), 1e-9);
  EXPECT_GT(passive_mtp_moment_allen2010(-80 * kRad, MtpPassiveSide::inferior), 200.0);
  EXPECT_NEAR(passive_mtp_moment_allen2010(-30 * kRad, MtpPassiveSide::inferior), 0.000025 * std::exp(11.5 * 30 * kRad), 1e-12);
  // the superior side resists the other way: toe curl (d > 0) gets a negative moment
  EXPECT_NEAR(passive_mtp_moment_allen2010(80 * kRad, MtpPassiveSide::superior), -0.000025 * std::exp(11.5 * 80 * kRad), 1e-9);
}

TEST(PassiveRienerEdrich1999, SmallInMidRange) {
  // a mid-range landing posture: ankle 10 deg plantar flexed, knee 40, hip 40 deg flexed
  const auto m = moments(10, 40, 40);
  EXPECT_LT(std::fabs(m[0]), 5.0);   // ankle
  EXPECT_LT(std::fabs(m[1]), 5.0);   // knee
  EXPECT_LT(std::fabs(m[2]), 10.0);  // hip (Riener & Edrich's own offset is +8.07 N m)
  EXPECT_LT(std::fabs(passive_mtp_moment_allen2010(0.0, MtpPassiveSide::inferior)), 1.0);  // MTP standing
}

TEST(PassiveRienerEdrich1999, RadiansAreTheDegreeFormulas) {
  const auto m = moments(-20, 5, -10);
  EXPECT_DOUBLE_EQ(m[0], passive_ankle_riener_edrich1999(-20, 5));
  EXPECT_DOUBLE_EQ(m[1], passive_knee_riener_edrich1999(-20, 5, -10));
  EXPECT_DOUBLE_EQ(m[2], passive_hip_riener_edrich1999(5, -10));
}
