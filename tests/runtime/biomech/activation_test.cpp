// activation profiles (eq 5.39, §5.4.10)
#include <gtest/gtest.h>

#include <cmath>

#include "kanegen/biomech/activation.h"

using namespace kanegen::biomech;

namespace {
// eq 5.39 as intended, restated
double quintic(double t, double t0, double t1) {
  double tau = (t - t0) / (t1 - t0);
  tau = std::min(1.0, std::max(0.0, tau));
  return tau * tau * tau * (6 * tau * tau - 15 * tau + 10);
}
}  // namespace

TEST(ActivationYeadonHiley2000, QuinticEndpoints) {
  EXPECT_DOUBLE_EQ(quintic_ramp_yeadon_hiley2000(0.0), 0.0);
  EXPECT_DOUBLE_EQ(quintic_ramp_yeadon_hiley2000(1.0), 1.0);
  EXPECT_DOUBLE_EQ(quintic_ramp_yeadon_hiley2000(0.5), 0.5);
  EXPECT_DOUBLE_EQ(quintic_ramp_slope_yeadon_hiley2000(0.0), 0.0);
  EXPECT_NEAR(quintic_ramp_slope_yeadon_hiley2000(0.5), 30 * 0.0625, 1e-15);
  // zero slope and curvature at both ends (numerically)
  const double h = 1e-4;
  EXPECT_NEAR(quintic_ramp_yeadon_hiley2000(h) / h, 0.0, 1e-6);
  EXPECT_NEAR((1 - quintic_ramp_yeadon_hiley2000(1 - h)) / h, 0.0, 1e-6);
}

TEST(ActivationYeadonHiley2000, UpDownProfileWithPlateau) {
  // ramp up 0.2 -> 0.9 from ts1 = 0.05 (full ramp 0.1 s), plateau, ramp down to 0.3 (full ramp 0.2 s)
  const auto a = make_activation_yeadon_hiley2000(0.2, 0.9, 0.3, 0.05, 0.1, 0.08, 0.2, "test");
  EXPECT_DOUBLE_EQ(a.ts2(), 0.05 + 0.1 + 0.08);
  // before: a0; the ramp only takes over once it exceeds a0
  EXPECT_DOUBLE_EQ(a.level(0.0), 0.2);
  EXPECT_DOUBLE_EQ(a.level(0.06), std::max(0.2, quintic(0.06, 0.05, 0.15)));
  EXPECT_DOUBLE_EQ(a.level(0.06), 0.2);  // quintic(0.06) = 0.0086 < a0
  // following the first quintic between a0 and a1
  EXPECT_NEAR(a.level(0.10), quintic(0.10, 0.05, 0.15), 1e-15);
  EXPECT_NEAR(a.level(0.10), 0.5, 1e-15);
  // capped at a1 once the quintic passes it, and on the plateau
  EXPECT_DOUBLE_EQ(a.level(0.14), 0.9);
  EXPECT_DOUBLE_EQ(a.level(0.20), 0.9);
  // the second ramp: descending quintic 1 -> 0 from ts2 over tr2, followed from a1 down to a2
  const double ts2 = a.ts2();
  EXPECT_DOUBLE_EQ(a.level(ts2 + 0.01), 0.9);  // 1 - quintic = 0.9986 > a1: still a1
  EXPECT_NEAR(a.level(ts2 + 0.1), 1 - quintic(ts2 + 0.1, ts2, ts2 + 0.2), 1e-15);
  EXPECT_NEAR(a.level(ts2 + 0.1), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(a.level(ts2 + 0.19), 0.3);  // reached a2
  EXPECT_DOUBLE_EQ(a.level(5.0), 0.3);
  // rate: zero on plateaus, matches the quintic's slope inside
  EXPECT_DOUBLE_EQ(a.rate(0.2), 0.0);
  EXPECT_NEAR(a.rate(0.10), 30 * 0.0625 / 0.1, 1e-12);
  EXPECT_NEAR(a.rate(ts2 + 0.1), -30 * 0.0625 / 0.2, 1e-12);
}

TEST(ActivationYeadonHiley2000, StaysWithinLevelsAndContinuous) {
  // ramp down then up (Appendix 5 "ankle dorsi flexion" row: 0.361, 0.038, 0.235, -0.021, 0.174, 0.169, 0.211)
  const auto a = make_activation_yeadon_hiley2000(0.361, 0.038, 0.235, -0.021, 0.174, 0.169, 0.211, "df");
  EXPECT_NEAR(a.ts2(), -0.021 + 0.174 + 0.169, 1e-15);
  double prev = a.level(-0.1);
  double max_jump = 0;
  for (int i = 1; i <= 100000; ++i) {
    const double t = -0.1 + 1.0 * i / 100000;
    const double v = a.level(t);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    EXPECT_GE(v, 0.038 - 1e-15);
    EXPECT_LE(v, 0.361 + 1e-15);
    max_jump = std::max(max_jump, std::fabs(v - prev));
    prev = v;
  }
  // 10 us steps: no jump larger than the steepest ramp allows (1.875/tr * dt)
  EXPECT_LT(max_jump, 1.875 / 0.174 * 1e-5 * 1.01);
  EXPECT_DOUBLE_EQ(a.level(0.0), std::min(0.361, 1 - quintic(0.0, -0.021, 0.153)));
}

TEST(ActivationYeadonHiley2000, ConstantAndValidation) {
  const auto c = make_activation_yeadon_hiley2000(0.4, 0.4, 0.4, 0.0, 0.07, 0.0, 0.07, "c");
  for (double t : {-1.0, 0.0, 0.03, 0.1, 2.0}) EXPECT_DOUBLE_EQ(c.level(t), 0.4);
  EXPECT_THROW(make_activation_yeadon_hiley2000(1.2, 0.4, 0.4, 0, 0.1, 0, 0.1, "x"), std::invalid_argument);
  EXPECT_THROW(make_activation_yeadon_hiley2000(0.2, 0.4, 0.4, 0, 0.0, 0, 0.1, "x"), std::invalid_argument);
  EXPECT_THROW(make_activation_yeadon_hiley2000(0.2, 0.4, 0.4, 0, 0.1, -0.1, 0.1, "x"), std::invalid_argument);
  EXPECT_THROW(make_activation_yeadon_hiley2000(0.2, NAN, 0.4, 0, 0.1, 0, 0.1, "x"), std::invalid_argument);
}
