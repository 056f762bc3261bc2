// Each processing step on synthetic data with a known answer: a gap filled exactly on a cubic, a
// filtered sine's amplitude, phase-wise filtering keeping a kink, events of a synthetic GRF,
// jump height of a ballistic flight both ways, joint centres and angles of markers placed at
// known angles, quintic splines reproducing a quintic.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "kanegen/data/gap_fill.h"
#include "kanegen/data/grf_events.h"
#include "kanegen/data/joint_angles.h"
#include "kanegen/data/joint_centres.h"
#include "kanegen/data/jump_height.h"
#include "kanegen/data/phase_filter.h"
#include "kanegen/data/quintic_spline.h"

using namespace kanegen::data;

namespace {
const double kNaN = std::nan("");
double cubic(double x) { return 0.5 * x * x * x - 2 * x * x + 3 * x - 1; }
}  // namespace

TEST(GapFill, CubicFillIsExactOnACubic) {
  std::vector<double> v;
  for (int i = 0; i < 20; ++i) v.push_back(cubic(0.1 * i));
  const auto truth = v;
  v[7] = v[8] = v[9] = kNaN;
  const auto gaps = fill_gaps(v, 3, GapInterpolation::cubic);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_TRUE(gaps[0].filled);
  for (int i = 7; i <= 9; ++i) EXPECT_NEAR(v[i], truth[i], 1e-12) << i;
}

TEST(GapFill, LinearFillIsExactOnALineAndLongGapsStayMissing) {
  std::vector<double> v;
  for (int i = 0; i < 30; ++i) v.push_back(2.0 + 0.5 * i);
  v[0] = kNaN;                                   // at the start: never filled
  v[5] = v[6] = kNaN;                            // short
  for (int i = 12; i < 17; ++i) v[i] = kNaN;     // 5 samples: too long
  const auto gaps = fill_gaps(v, 3, GapInterpolation::linear);
  ASSERT_EQ(gaps.size(), 3u);
  EXPECT_TRUE(gaps[0].at_edge && !gaps[0].filled);
  EXPECT_TRUE(gaps[1].filled);
  EXPECT_DOUBLE_EQ(v[5], 4.5);
  EXPECT_DOUBLE_EQ(v[6], 5.0);
  EXPECT_FALSE(gaps[2].filled);
  EXPECT_EQ(gaps[2].length, 5u);
  for (int i = 12; i < 17; ++i) EXPECT_TRUE(std::isnan(v[i]));
  EXPECT_NE(describe_gaps(gaps, 3, GapInterpolation::linear).find("not filled: 1 samples from index 0 (at an end), 5 samples from index 12"),
            std::string::npos);
}

TEST(PhaseFilter, PassesASlowSineAndRemovesFastNoise) {
  const double fs = 200, pi = M_PI;
  std::vector<double> x, slow;
  for (int i = 0; i < 800; ++i) {
    const double t = i / fs;
    slow.push_back(std::sin(2 * pi * 2 * t));
    x.push_back(slow.back() + 0.2 * std::sin(2 * pi * 40 * t));
  }
  const auto y = lowpass_in_phases(x, fs, 10, {});
  // interior: the 2 Hz sine passes (gain 1/sqrt(1 + (2/10)^8) ~ 1), the 40 Hz one is cut
  // (gain 1/sqrt(1 + 4^8) = 0.0039)
  double err = 0;
  for (int i = 100; i < 700; ++i) err = std::max(err, std::fabs(y[i] - slow[i]));
  EXPECT_LT(err, 0.2 * 0.0039 + 2e-3);
}

TEST(PhaseFilter, FilteringPhasesSeparatelyKeepsTheKink) {
  // a ramp that stops at sample 100 (a landing): filtered across, the kink is rounded; filtered
  // in two phases, each side stays nearly straight (the filter's start-up from a steady state
  // leaves a few mm at a phase end of a ramp)
  std::vector<double> x;
  for (int i = 0; i < 200; ++i) x.push_back(i < 100 ? -0.02 * (i - 100) : 0.0);
  const auto across = lowpass_in_phases(x, 100, 5, {});
  const auto split = lowpass_in_phases(x, 100, 5, {100});
  double e_across = 0, e_split = 0;
  for (int i = 90; i < 110; ++i) e_across = std::max(e_across, std::fabs(across[i] - x[i])), e_split = std::max(e_split, std::fabs(split[i] - x[i]));
  EXPECT_GT(e_across, 0.01);
  EXPECT_LT(e_split, 0.006);
  EXPECT_LT(e_split, 0.5 * e_across);
  for (int i = 100; i < 110; ++i) EXPECT_NEAR(split[i], 0.0, 1e-12) << i;  // the flat phase untouched
}

TEST(PhaseFilter, CutoffSelectionFindsTheSignalBand) {
  const double fs = 250;
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(std::sin(2 * M_PI * 5 * i / fs));
  CutoffChoice psd{CutoffMethod::cumulative_psd, 0, 0.95, {}};
  EXPECT_NEAR(choose_cutoff(x, fs, 0, x.size(), psd), 5, 0.6);
  CutoffChoice given{CutoffMethod::given, 12, 0.95, {}};
  EXPECT_EQ(choose_cutoff(x, fs, 0, x.size(), given), 12);
}

TEST(GrfEvents, ThesisThresholdOnASyntheticForce) {
  // 1 kHz: contact from 0.100 s to 0.400 s (half-sine, 2000 N peak), flight, landing at 0.800 s
  std::vector<double> t, f;
  for (int i = 0; i < 1000; ++i) {
    const double s = i / 1000.0;
    t.push_back(s);
    f.push_back(s > 0.1 && s < 0.4 ? 2000 * std::sin(M_PI * (s - 0.1) / 0.3) : s >= 0.8 ? 1500 : 0.0);
  }
  const auto e = drop_jump_events(t, f);
  // first sample above 10 N: 2000 sin(pi k / 300) > 10 for k >= 1 -> 0.101 s; last above at 0.399 s
  EXPECT_NEAR(e.contact.touchdown_s, 0.101, 1e-9);
  EXPECT_NEAR(*e.contact.takeoff_s, 0.400, 1e-9);
  EXPECT_NEAR(*e.landing_s, 0.800, 1e-9);
  EXPECT_NEAR(*e.flight_time_s, 0.400, 1e-9);
  EXPECT_NEAR(e.contact_time_s, 0.299, 1e-9);
  // a one-sample spike in flight is a contact by the thesis' rule, skipped with a minimum duration
  f[600] = 50;
  EXPECT_EQ(find_contacts(t, f).size(), 3u);
  EXPECT_EQ(find_contacts(t, f, 10, 5).size(), 2u);
}

// an impact that bounces the foot off the plate for a few samples: two contacts by the thesis'
// rule, one from the first rise to the true take-off with a minimum flight; a flight longer than
// the minimum still separates the landing
TEST(GrfEvents, ShortBounceAfterTheImpactIsOneContact) {
  std::vector<double> t, f;
  for (int i = 0; i < 1000; ++i) {
    t.push_back(i / 1000.0);
    const bool bounce = i >= 108 && i < 114;
    f.push_back(i > 100 && i < 400 && !bounce ? 1000 : i >= 800 ? 1500 : 0.0);
  }
  EXPECT_EQ(find_contacts(t, f).size(), 3u);
  const auto e = drop_jump_events(t, f, 10, 1, 20);
  EXPECT_NEAR(e.contact.touchdown_s, 0.101, 1e-9);
  EXPECT_NEAR(*e.contact.takeoff_s, 0.400, 1e-9);
  EXPECT_NEAR(*e.landing_s, 0.800, 1e-9);
  // the first run alone is 7 samples: skipped by a minimum contact unless merged first
  EXPECT_NEAR(find_contacts(t, f, 10, 20).front().touchdown_s, 0.114, 1e-9);
  EXPECT_NEAR(find_contacts(t, f, 10, 20, 20).front().touchdown_s, 0.101, 1e-9);
  EXPECT_EQ(find_contacts(t, f, 10, 1, 500).size(), 1u);
  EXPECT_THROW(find_contacts(t, f, 10, 1, 0), std::invalid_argument);
}

TEST(JumpHeight, BallisticFlightGivesTheSameHeightBothWays) {
  // 70 kg lands at -2.5 m/s, a half-sine contact of 0.3 s beyond body weight sends it off at
  // +2.0 m/s; it lands again after 2 v / g
  const double m = 70, g = kGravity, tc = 0.3, fs = 2000, v0 = -2.5, v1 = 2.0;
  const double amp = (v1 - v0) * M_PI / (2 * tc);  // peak of the extra acceleration
  std::vector<double> t, f;
  for (int i = 0; i <= static_cast<int>(tc * fs); ++i) {
    t.push_back(i / fs);
    f.push_back(m * (g + amp * std::sin(M_PI * t.back() / tc)));
  }
  const double v = velocity_from_impulse(t, f, 0, t.size() - 1, m, v0);
  EXPECT_NEAR(v, v1, 1e-4);  // trapezoidal rule at 2 kHz
  const double flight = 2 * v1 / g;
  EXPECT_NEAR(jump_height_from_takeoff_velocity(v), jump_height_from_flight_time(flight), 1e-4);
  EXPECT_NEAR(jump_height_from_flight_time(flight), v1 * v1 / (2 * g), 1e-12);
  // the touchdown velocity from a free-fall parabola, and from the drop height
  std::vector<double> tt, h;
  for (int i = 0; i < 10; ++i) tt.push_back(0.01 * i), h.push_back(1 + 0.3 * tt.back() - 0.5 * g * tt.back() * tt.back());
  EXPECT_NEAR(flight_velocity_fit(tt, h, 0, 9), 0.3 - g * 0.09, 1e-9);
  EXPECT_NEAR(fall_velocity(0.31, 0.0), -std::sqrt(2 * g * 0.31), 1e-12);
}

TEST(JointAngles, MarkersPlacedAtKnownAngles) {
  using V = Eigen::Vector2d;
  const auto at = [](const V& from, double angle, double length) { return V(from + length * V(std::cos(angle), std::sin(angle))); };
  const double pi = M_PI;
  // trunk leaning 8 deg forward, thigh 30 deg forward of the trunk line, knee flexed 40 deg
  const V hip(0, 1), neck = at(hip, pi / 2 - 8 * pi / 180, 0.5);
  const double thigh = -pi / 2 - 8 * pi / 180 + 30 * pi / 180;
  const V knee = at(hip, thigh, 0.45), ankle = at(knee, thigh - 40 * pi / 180, 0.42);
  EXPECT_NEAR(trunk_orientation(hip, neck), pi / 2 - 8 * pi / 180, 1e-12);
  EXPECT_NEAR(hip_flexion(neck, hip, knee), 30 * pi / 180, 1e-12);
  EXPECT_NEAR(knee_flexion(hip, knee, ankle), 40 * pi / 180, 1e-12);
  // foot: sole turned 15 deg toes-down from perpendicular to a vertical shank = 15 deg plantar flexion
  const V a(0, 0.1), k(0, 0.5);
  const double sole = -15 * pi / 180, rf = kModelRearFootAngle;
  const V mtp = a - 0.15 * V(std::cos(sole + pi - rf), std::sin(sole + pi - rf));
  EXPECT_NEAR(ankle_plantar_flexion(k, a, mtp), 15 * pi / 180, 1e-12);
  EXPECT_NEAR(mtp_angle(a, mtp, at(mtp, sole, 0.05)), 0, 1e-12);
  EXPECT_NEAR(mtp_angle(a, mtp, at(mtp, 0.0, 0.05)), sole, 1e-12);  // forefoot flat, heel up
  // arm 50 deg forward of the trunk, elbow flexed 70 deg
  const V shoulder(0.05, 1.45), hip2(0, 1), elbow = at(shoulder, std::atan2(-0.45, -0.05) + 50 * pi / 180, 0.3);
  const V wrist = at(elbow, std::atan2(elbow.y() - shoulder.y(), elbow.x() - shoulder.x()) + 70 * pi / 180, 0.25);
  EXPECT_NEAR(shoulder_flexion(hip2, shoulder, elbow), 50 * pi / 180, 1e-12);
  EXPECT_NEAR(elbow_flexion(shoulder, elbow, wrist), 70 * pi / 180, 1e-12);
}

TEST(JointCentres, DavisHipInThePelvisFrameAndRoosenNeck) {
  // pelvis in the OpenSim frame (X anterior, Y up, Z right), level
  const Eigen::Vector3d la(0, 1, -0.12), ra(0, 1, 0.12), lp(-0.15, 1.02, -0.05), rp(-0.15, 1.02, 0.05);
  const double L = 0.9, c = 0.115 * L - 0.0153, xdis = 0.1288 * L - 0.04856, th = 0.5, b = 0.314;
  // pelvis frame x = +X; y (to the left) = -Z; z = x cross y; tilt of the PSIS-ASIS line ignored
  // by construction only in the plane: the frame's x is the ASIS-PSIS direction made normal to y
  const Eigen::Vector3d back = Eigen::Vector3d(0, 1, 0) - Eigen::Vector3d(-0.15, 1.02, 0);
  const Eigen::Vector3d x = back.normalized(), y(0, 0, -1), z = x.cross(y);
  const double hx = c * std::cos(th) * std::sin(b) - xdis * std::cos(b), hy = c * std::sin(th) - 0.12;
  const double hz = -xdis * std::sin(b) - c * std::cos(th) * std::cos(b);
  const auto h = hip_centres_davis(la, ra, lp, rp, L);
  const Eigen::Vector3d o(0, 1, 0);
  EXPECT_LT((h.right - (o + hx * x + hy * y + hz * z)).norm(), 1e-12);
  EXPECT_GT(h.right.z(), 0);  // to the right of the midline, inside the ASIS
  EXPECT_LT(h.right.z(), 0.12);
  EXPECT_LT(h.right.y(), 1);  // below and behind the ASIS
  EXPECT_LT(h.right.x(), 0);
  EXPECT_NEAR(h.left.z(), -h.right.z(), 1e-12);
  EXPECT_LT((neck_centre_roosen({0, 1.4, 0}, {0.16, 1.4, 0}) - Eigen::Vector3d(0.02, 1.4, 0)).norm(), 1e-15);
}

TEST(QuinticSpline, ReproducesAQuinticWithDerivatives) {
  const auto p = [](double t) { return t * t * t * t * t - 2 * t * t * t + t; };
  const auto dp = [](double t) { return 5 * t * t * t * t - 6 * t * t + 1; };
  std::vector<double> t, v;
  for (int i = 0; i < 40; ++i) t.push_back(0.5 + 0.025 * i + 0.004 * std::sin(i)), v.push_back(p(t.back()));
  const QuinticSpline s(t, v);
  for (double x = t.front(); x <= t.back(); x += 0.0137) {
    EXPECT_NEAR(s(x), p(x), 1e-9) << x;
    EXPECT_NEAR(s.derivative(x, 1), dp(x), 1e-7) << x;
  }
  EXPECT_NEAR(s(t[17]), v[17], 1e-12);  // interpolating: passes through the samples
  EXPECT_THROW(s(t.back() + 0.1), std::out_of_range);
  EXPECT_THROW(QuinticSpline({0, 1, 2}, {0, 1, 2}), std::invalid_argument);
}
