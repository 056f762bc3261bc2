// torque generators against hand computation from the thesis tables (eqs 5.14-5.23)
#include <gtest/gtest.h>

#include <cmath>

#include "kanegen/biomech/torque.h"

using namespace kanegen::biomech;

namespace {

// an independent re-statement of eqs 5.14-5.23 (eccentric branch with + T_max), table values passed in
struct Hand {
  double tmax, t0, wmax, wc, amin, m, w1, k2 = 0, topt = 0;
  double tc() const { return t0 * wc / wmax; }                                            // eq 5.16
  double c() const { return tc() * (wmax + wc); }                                         // eq 5.17
  double we() const { return (tmax - t0) * wmax * wc / (t0 * 4.3 * (wmax + wc)); }        // eq 5.19
  double e() const { return -(tmax - t0) * we(); }                                        // eq 5.20
  double t4(double w) const { return w >= 0 ? c() / (wc + w) - tc() : e() / (we() - w) + tmax; }  // 5.15/5.18
  double act(double w) const { return amin + (1 - amin) / (1 + std::exp(-(w - w1) / m)); }      // eq 5.22
  double tth(double th) const { return std::max(0.0, 1 - k2 * (th - topt) * (th - topt)); }     // eq 5.23
  double torque(double th, double w) const { return t4(w) * act(w) * tth(th); }                 // eq 5.14
};

// Table 6.1, ankle dorsiflexion
const Hand kDorsi{99.17, 71.36, 13.34, 4.65, 0.79, 0.67, 0.60, 1.95, 2.40};

TorqueGeneratorKing2006 dorsi() {
  return make_torque_generator_king2006({99.17, 71.36, 13.34, 4.65, 0.79, 0.67, 0.60},
                                        {1.95, 2.40}, "Table 6.1");
}

}  // namespace

TEST(TorqueKing2006, AnkleDorsiflexionMatchesHandValues) {
  const TorqueGeneratorKing2006 g = dorsi();
  // isometric at the optimum angle: T0 a(0)
  EXPECT_NEAR(torque_monoarticular_king2006(g, 2.40, 0.0), 71.36 * kDorsi.act(0.0), 1e-10);
  // offline value of the same formula (python, double precision)
  EXPECT_NEAR(torque_monoarticular_king2006(g, 2.40, 0.0), 60.71979715638322, 1e-9);
  // concentric, eccentric, fast concentric, fast eccentric, away from the optimum angle
  const double pts[][3] = {{2.0, 3.0, 22.99980321728303}, {2.6, -2.0, 69.86964357185407},
                           {2.4, 8.0, 10.50028869402625}, {1.9, -6.0, 39.59459737695854}};
  for (const auto& p : pts) {
    EXPECT_NEAR(torque_monoarticular_king2006(g, p[0], p[1]), kDorsi.torque(p[0], p[1]), 1e-10) << p[0] << "," << p[1];
    EXPECT_NEAR(torque_monoarticular_king2006(g, p[0], p[1]), p[2], 1e-9);
  }
}

TEST(TorqueKing2006, TetanicBranchesMeetAtT0WithSlopeRatio43) {
  const TorqueGeneratorKing2006 g = dorsi();
  const double h = 1e-6;
  // value continuity at omega = 0
  EXPECT_NEAR(tetanic_torque_yeadon2006(g.tv, 0.0), 71.36, 1e-12);
  EXPECT_NEAR(tetanic_torque_yeadon2006(g.tv, -1e-12), 71.36, 1e-9);
  // one-sided slopes by differences of the function under test; ratio eccentric:concentric = 4.3
  const double s_con = (tetanic_torque_yeadon2006(g.tv, h) - tetanic_torque_yeadon2006(g.tv, 0.0)) / h;
  const double s_ecc = (tetanic_torque_yeadon2006(g.tv, 0.0) - tetanic_torque_yeadon2006(g.tv, -h)) / h;
  EXPECT_NEAR(s_ecc / s_con, 4.3, 1e-4);
  // hand slopes: concentric -T0 (wmax + wc)/(wmax wc), eccentric 4.3 times that
  const double hand_con = -71.36 * (13.34 + 4.65) / (13.34 * 4.65);
  EXPECT_NEAR(s_con, hand_con, 1e-3);
  EXPECT_NEAR(tetanic_torque_slope_yeadon2006(g.tv, 0.0), hand_con, 1e-9);
  EXPECT_NEAR(tetanic_torque_slope_yeadon2006(g.tv, -1e-15), 4.3 * hand_con, 1e-6);
  // asymptotes: T -> T_max eccentrically, zero at omega_max
  EXPECT_NEAR(tetanic_torque_yeadon2006(g.tv, -1e7), 99.17, 1e-3);
  EXPECT_NEAR(tetanic_torque_yeadon2006(g.tv, 13.34), 0.0, 1e-10);
  // the full torque is continuous at 0 too (the differential activation is smooth)
  EXPECT_NEAR(torque_monoarticular_king2006(g, 2.2, -1e-12), torque_monoarticular_king2006(g, 2.2, 0.0), 1e-9);
}

TEST(TorqueKing2006, TorqueAngleQuadraticAndClip) {
  const TorqueAngleParams ta{1.95, 2.40};
  EXPECT_DOUBLE_EQ(torque_angle_king2006(ta, 2.40), 1.0);
  EXPECT_NEAR(torque_angle_king2006(ta, 2.90), 1 - 1.95 * 0.25, 1e-14);
  // beyond 1/sqrt(k2) from the optimum the proportion would go negative: clipped to zero
  EXPECT_DOUBLE_EQ(torque_angle_king2006(ta, 2.40 + 1.0), 0.0);
}

TEST(TorqueLewis2011, KneeFlexionBiarticularCombinesAngles) {
  // Table 6.5 biarticular column
  const Hand hand{254.38, 184.24, 15.14, 2.28, 0.99, 0.87, 1.05, 1.42, 5.36};
  const TorqueGeneratorKing2006 g =
      make_torque_generator_king2006({254.38, 184.24, 15.14, 2.28, 0.99, 0.87, 1.05}, {1.42, 5.36}, "Table 6.5 bi");
  const double r = 0.68;
  const double tp = 0.9 * M_PI, ts = M_PI + 0.5, wp = 1.5, ws = -2.0;
  const double expected = hand.torque(tp + r * ts, wp + r * ws);
  EXPECT_NEAR(torque_biarticular_lewis2011(g, r, tp, ts, wp, ws), expected, 1e-10);
  EXPECT_NEAR(expected, 169.9358634578148, 1e-9);
  // eccentric combined velocity
  EXPECT_NEAR(torque_biarticular_lewis2011(g, r, tp, ts, -1.0, -2.0), hand.torque(tp + r * ts, -1.0 - 2 * r), 1e-10);
}

TEST(TorqueAllen2010, MtpExtensionSevenParameters) {
  // Table 6.4 with omega_c = 4.58 (docs/biomech.md)
  const Hand hand{165.79, 120.39, 25.32, 4.58, 0.97, 0.11, 1.56};
  const TorqueGeneratorAllen2010 g = make_torque_generator_allen2010({165.79, 120.39, 25.32, 4.58, 0.97, 0.11, 1.56},
                                                                     "Table 6.4");
  const double pts[][2] = {{0.0, 116.77830250395192}, {4.0, 54.11181530911548}, {-3.0, 156.33175724423785}};
  for (const auto& p : pts) {
    EXPECT_NEAR(torque_mtp_allen2010(g, p[0]), hand.t4(p[0]) * hand.act(p[0]), 1e-10);
    EXPECT_NEAR(torque_mtp_allen2010(g, p[0]), p[1], 1e-9);
  }
}

TEST(TorqueKing2006, RejectsImpossibleParameters) {
  EXPECT_THROW(make_torque_generator_king2006({70, 71.36, 13.34, 4.65, 0.79, 0.67, 0.6}, {1.95, 2.4}, "x"),
               std::invalid_argument);  // Tmax < T0
  EXPECT_THROW(make_torque_generator_king2006({99, 71.36, 13.34, 4.65, 0.79, 0.0, 0.6}, {1.95, 2.4}, "x"),
               std::invalid_argument);  // m = 0
  EXPECT_THROW(make_torque_generator_king2006({99, 71.36, 13.34, 4.65, 1.2, 0.67, 0.6}, {1.95, 2.4}, "x"),
               std::invalid_argument);  // a_min > 1
  EXPECT_THROW(make_torque_generator_king2006({99, 71.36, 13.34, 4.65, 0.79, 0.67, 0.6}, {-1, 2.4}, "x"),
               std::invalid_argument);  // k2 < 0
}
