// foot-ground contact (eqs 5.3-5.4)
#include <gtest/gtest.h>

#include <cmath>

#include "kanegen/biomech/contact.h"

using namespace kanegen::biomech;

namespace {
// Table 7.10
const ContactVertical kToe{2.9e4, 1.7e5, 3.8e6};
const ContactVertical kHeel{1.0e5, 9.4e5, 3.4e5};
const ContactHorizontal kHor{19, 3623, 1.1e5};
}  // namespace

TEST(GroundContact, ZeroAboveGround) {
  const ContactOptions opt;
  const ContactAnchor anchor{true, 0.0};
  for (double z : {0.0, 1e-9, 0.01, 0.5}) {
    const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.01, z, 0.3, -3.0}, anchor);
    EXPECT_EQ(f.fy, 0.0);
    EXPECT_EQ(f.fz, 0.0);
  }
}

TEST(GroundContact, HandValuesInCompression) {
  const ContactOptions opt;  // z|z|, text damping, clamp
  const ContactAnchor anchor{true, 0.02};
  const PointState s{0.025, -0.005, 0.01, -0.5};
  const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, s, anchor);
  // eq 5.3 with the non-linear term k2 z|z|
  const double z = -0.005, zd = -0.5;
  const double rz = -(2.9e4 * z + 1.7e5 * z * std::fabs(z)) - 3.8e6 * zd * std::fabs(z);
  EXPECT_NEAR(f.fz, rz, 1e-9);
  EXPECT_NEAR(rz, 145 + 4.25 + 9500, 1e-9);
  // eq 5.4 about the anchor
  const double y = 0.005, yd = 0.01;
  EXPECT_NEAR(f.fy, (-(19 * y + 3623 * y * std::fabs(y)) - 1.1e5 * yd * std::fabs(y)) * rz, 1e-7);
  EXPECT_LT(f.fy, 0.0);  // anterior of the anchor and moving forward: pushed back
  // the heel uses its own vertical parameters
  const ContactForce fh = ground_contact_mcerlain_naylor2017(kHeel, kHor, opt, s, anchor);
  EXPECT_NEAR(fh.fz, -(1.0e5 * z + 9.4e5 * z * std::fabs(z)) - 3.4e5 * zd * std::fabs(z), 1e-9);
}

TEST(GroundContact, ContinuousAtTouchdown) {
  const ContactOptions opt;
  const ContactAnchor anchor{true, 0.0};
  // approaching z = 0 from below at landing speed, the force tends to zero
  for (double z : {-1e-4, -1e-6, -1e-8}) {
    const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.001, z, 0.1, -3.4}, anchor);
    EXPECT_LT(f.fz, 2.9e4 * 1.1 * std::fabs(z) + 3.8e6 * 3.4 * std::fabs(z) * 1.01);
    EXPECT_GE(f.fz, 0.0);
  }
  const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.001, -1e-12, 0.1, -3.4}, anchor);
  EXPECT_LT(f.fz, 1e-4);
  EXPECT_LT(std::fabs(f.fy), 1e-3);
}

TEST(GroundContact, HorizontalSpringAnchoredAtFirstTouch) {
  ContactAnchor anchor;
  // two accepted states straddling touchdown: z from +1 mm to -1 mm while y goes 0.010 -> 0.012
  update_contact_anchor(anchor, {0.010, 0.001, 0.5, -2}, {0.012, -0.001, 0.5, -2});
  ASSERT_TRUE(anchor.touched);
  EXPECT_NEAR(anchor.y0, 0.011, 1e-15);
  // later states do not move the anchor, while in contact or after leaving (no re-anchoring)
  update_contact_anchor(anchor, {0.012, -0.001, 0.5, -2}, {0.015, -0.004, 0.2, -1});
  EXPECT_NEAR(anchor.y0, 0.011, 1e-15);
  update_contact_anchor(anchor, {0.015, -0.004, 0, 1}, {0.016, 0.002, 0, 1});
  update_contact_anchor(anchor, {0.016, 0.002, 0, -1}, {0.030, -0.001, 0, -1});
  EXPECT_NEAR(anchor.y0, 0.011, 1e-15);
  // with re-anchoring the second touch moves it
  ContactAnchor re;
  update_contact_anchor(re, {0.010, 0.001, 0, -2}, {0.012, -0.001, 0, -2}, true);
  update_contact_anchor(re, {0.015, -0.004, 0, 1}, {0.016, 0.002, 0, 1}, true);
  EXPECT_FALSE(re.touched);
  update_contact_anchor(re, {0.028, 0.001, 0, -1}, {0.030, -0.001, 0, -1}, true);
  EXPECT_NEAR(re.y0, 0.029, 1e-15);
  // the horizontal force vanishes at the anchor and restores towards it
  const ContactOptions opt;
  const ContactForce at = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.011, -0.003, 0, 0}, anchor);
  EXPECT_NEAR(at.fy, 0.0, 1e-12);
  EXPECT_GT(at.fz, 0.0);
  const ContactForce behind = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.001, -0.003, 0, 0}, anchor);
  EXPECT_GT(behind.fy, 0.0);
  const ContactForce ahead = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.021, -0.003, 0, 0}, anchor);
  EXPECT_NEAR(ahead.fy, -behind.fy, 1e-9);  // odd spring (y|y|)
  // not yet anchored: no horizontal force
  const ContactForce none = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.5, -0.003, 1, 0}, ContactAnchor{});
  EXPECT_EQ(none.fy, 0.0);
}

TEST(GroundContact, ListingAndLiteralOptions) {
  ContactOptions lit;
  lit.nonlinear = NonlinearTerm::x_cubed;
  lit.damping = DampingSign::listing;
  lit.clamp_vertical_nonnegative = false;
  const ContactAnchor anchor{true, 0.0};
  const PointState s{0.004, -0.006, -0.02, -0.3};
  const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, lit, s, anchor);
  // TD_v2.al lines 685 and 691
  const double rz = -2.9e4 * s.z - 1.7e5 * s.z * s.z * s.z + 3.8e6 * s.zdot * std::fabs(s.z);
  EXPECT_NEAR(f.fz, rz, 1e-9);
  EXPECT_NEAR(f.fy, -rz * (19 * s.y + 3623 * s.y * s.y * s.y - 1.1e5 * s.ydot * s.y), 1e-9);
  // eq 5.3 as printed (z^2) and the clamp: rising out quickly, the unclamped text damping pulls down
  ContactOptions sq;
  sq.nonlinear = NonlinearTerm::x_squared;
  sq.clamp_vertical_nonnegative = false;
  const PointState rising{0, -0.004, 0, 0.8};
  const ContactForce fs = ground_contact_mcerlain_naylor2017(kToe, kHor, sq, rising, anchor);
  EXPECT_NEAR(fs.fz, -(2.9e4 * -0.004 + 1.7e5 * 0.004 * 0.004) - 3.8e6 * 0.8 * 0.004, 1e-9);
  EXPECT_LT(fs.fz, 0.0);
  const ContactForce fc = ground_contact_mcerlain_naylor2017(kToe, kHor, ContactOptions{}, rising, anchor);
  EXPECT_EQ(fc.fz, 0.0);
}

// the clamp of eq 5.3: a point rising faster than its damping lets it rebound gets no force, and
// the unclamped value (the driver's event function) is the eq 5.3 expression, negative there
TEST(GroundContact, ClampAndUnclampedForce) {
  const ContactOptions opt;  // clamp on
  const ContactAnchor anchor{true, 0.0};
  const double z = -0.01;
  for (double zd : {-0.3, 0.0, 0.05, 0.3}) {
    const PointState s{0.0, z, 0.0, zd};
    const double raw = -(2.9e4 * z + 1.7e5 * z * std::fabs(z)) - 3.8e6 * zd * std::fabs(z);
    EXPECT_NEAR(vertical_force_unclamped(kToe, opt, s), raw, 1e-9);
    const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, s, anchor);
    EXPECT_NEAR(f.fz, std::max(raw, 0.0), 1e-9);
  }
  // rising at 0.3 m/s from 1 cm deep: 290 + 17 N of spring against 11 400 N of damping
  EXPECT_LT(vertical_force_unclamped(kToe, opt, {0.0, z, 0.0, 0.3}), 0.0);
  EXPECT_EQ(ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {0.0, z, 0.0, 0.3}, anchor).fz, 0.0);
}

// the C1 ramp clamp: 0 below 0, within w/2 of max(R, 0), value and slope continuous at 0 and w
TEST(GroundContact, SmoothClampIsC1AndNearTheExactClamp) {
  const double w = 1.0, h = 1e-7;
  for (double r : {-100.0, -1e-3, 0.0, 1e-3, 0.3, 0.999, 1.0, 1.5, 100.0, 1e4}) {
    EXPECT_GE(clamp_smooth(r, w), 0.0);
    EXPECT_LE(std::fabs(clamp_smooth(r, w) - std::max(r, 0.0)), 0.5 * w + 1e-15) << r;
  }
  EXPECT_EQ(clamp_smooth(-1.0, w), 0.0);
  EXPECT_DOUBLE_EQ(clamp_smooth(0.5, w), 0.125);      // R^2 / 2w
  EXPECT_DOUBLE_EQ(clamp_smooth(3.0, w), 2.5);        // R - w/2
  for (double knot : {0.0, w}) {
    EXPECT_NEAR(clamp_smooth(knot - h, w), clamp_smooth(knot + h, w), 2.1 * h);  // continuous
    const double left = (clamp_smooth(knot - h, w) - clamp_smooth(knot - 2 * h, w)) / h;
    const double right = (clamp_smooth(knot + 2 * h, w) - clamp_smooth(knot + h, w)) / h;
    EXPECT_NEAR(left, right, 1e-5) << knot;         // slope continuous (0 at 0, 1 at w)
  }
  EXPECT_EQ(clamp_smooth(-1.0, 0.0), 0.0);            // w = 0: the exact clamp
  EXPECT_EQ(clamp_smooth(0.25, 0.0), 0.25);
  // the contact force uses it
  ContactOptions opt;
  opt.clamp_smoothing_N = w;
  const PointState s{0.0, -0.01, 0.0, 0.0};
  const double raw = vertical_force_unclamped(kToe, opt, s);
  EXPECT_NEAR(ground_contact_mcerlain_naylor2017(kToe, kHor, opt, s, ContactAnchor{}).fz, raw - 0.5 * w, 1e-9);
}
