// take-off detection on synthetic contact histories (§7.4, §7.5.4)
#include <gtest/gtest.h>

#include "kanegen/simulate/takeoff.h"

namespace kanegen::simulate {
namespace {

// contact flags of a synthetic trajectory: z(t) for each of three points, sampled every 1 ms
TEST(Takeoff, SyntheticTrajectory) {
  // contact 0-50 ms, a 20 ms flight, contact to 0.312 s with the heel lifting at 0.25 s, then flight
  auto z = [](int i, double t) {
    if (t >= 0.050 && t < 0.070) return 0.01;
    if (i == 2 && t >= 0.25) return 0.02;
    if (t >= 0.312) return 0.01;
    return -0.005;
  };
  TakeoffTracker tr(0.2);
  tr.start(0.0, true);
  double t_off = -1;
  for (int k = 1; k <= 600 && t_off < 0; ++k) {
    const double t = k * 1e-3;
    if (tr.update(t, z(0, t) <= 0 || z(1, t) <= 0 || z(2, t) <= 0)) t_off = t;
  }
  EXPECT_NEAR(t_off, 0.312, 1e-12);
  EXPECT_NEAR(tr.takeoff_time(), 0.312, 1e-12);
  EXPECT_EQ(tr.flights_before_min(), 1);
  EXPECT_NEAR(tr.flight_time_before_min(), 0.020, 1e-12);
  // further updates change nothing
  EXPECT_TRUE(tr.update(0.4, true));
  EXPECT_NEAR(tr.takeoff_time(), 0.312, 1e-12);
}

TEST(Takeoff, FlightAcrossMinimumTimeEndsAtMinimumTime) {
  TakeoffTracker tr(0.2);
  tr.start(0.0, true);
  EXPECT_FALSE(tr.update(0.1, true));
  EXPECT_FALSE(tr.update(0.19, false));  // flight before 0.2: continues
  EXPECT_FALSE(tr.taken_off());
  EXPECT_TRUE(tr.update(0.2, false));    // still airborne at 0.2: take-off
  EXPECT_NEAR(tr.takeoff_time(), 0.2, 1e-15);
  EXPECT_NEAR(tr.flight_time_before_min(), 0.01, 1e-12);
  EXPECT_EQ(tr.flights_before_min(), 1);
}

}  // namespace
}  // namespace kanegen::simulate
