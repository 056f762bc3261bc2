// series elastic / contractile component interaction (eqs 5.24-5.27): tends to the direct torque as K -> inf
#include <gtest/gtest.h>

#include <cmath>

#include "kanegen/biomech/activation.h"
#include "kanegen/biomech/series_elastic.h"
#include "kanegen/biomech/torque.h"

using namespace kanegen::biomech;

namespace {
TorqueGeneratorKing2006 dorsi() {  // Table 6.1
  return make_torque_generator_king2006({99.17, 71.36, 13.34, 4.65, 0.79, 0.67, 0.60}, {1.95, 2.40}, "Table 6.1");
}
}  // namespace

TEST(SeriesElasticLewis2011, InverseRecoversVelocityOnBothBranches) {
  const TorqueGeneratorKing2006 g = dorsi();
  const TetanicInverse inv = make_tetanic_inverse(g.tv);
  for (double w : {-8.0, -3.0, -0.5, -1e-3, 0.0, 1e-3, 0.7, 4.0, 12.0, 20.0}) {
    const double act = 0.6, tth = torque_angle_king2006(g.ta, 2.1), ad = differential_activation_forrester2011(g.tv.p, 1.3);
    const double t = act * tth * ad * tetanic_torque_yeadon2006(g.tv, w);
    EXPECT_NEAR(cc_velocity_lewis2011(inv, act, tth, ad, t), w, 1e-10 * (1 + std::fabs(w))) << w;
  }
  // by hand: concentric omega = c/(h + Tc) - omega_c, eccentric omega = omega_e - E/(h - Tmax)
  const double tc = 71.36 * 4.65 / 13.34, c = tc * (13.34 + 4.65);
  const double we = (99.17 - 71.36) * 13.34 * 4.65 / (71.36 * 4.3 * (13.34 + 4.65)), e = -(99.17 - 71.36) * we;
  EXPECT_NEAR(solve_tetanic_torque(inv, 30.0), c / (30.0 + tc) - 4.65, 1e-12);
  EXPECT_NEAR(solve_tetanic_torque(inv, 90.0), we - e / (90.0 - 99.17), 1e-12);
  // beyond 98% of the way to T_max the CC yields along the C1 linear continuation, monotonically
  const double hi = 99.17 - 0.02 * (99.17 - 71.36);
  EXPECT_NEAR(solve_tetanic_torque(inv, hi + 5.0), inv.w_hi + inv.s_hi * 5.0, 1e-9);
  EXPECT_LT(solve_tetanic_torque(inv, hi + 6.0), solve_tetanic_torque(inv, hi + 5.0));
  EXPECT_LT(solve_tetanic_torque(inv, hi + 1e-9), solve_tetanic_torque(inv, hi - 1e-9));
}

TEST(SeriesElasticLewis2011, TendsToDirectTorqueAsStiffnessGrows) {
  const TorqueGeneratorKing2006 g = dorsi();
  const TetanicInverse inv = make_tetanic_inverse(g.tv);
  const auto act = make_activation_yeadon_hiley2000(0.3, 0.8, 0.5, 0.02, 0.1, 0.05, 0.1, "a");
  // prescribed component angle: lengthening and shortening at up to 3.8 rad/s
  const double f = 2.0, amp = 0.3;
  auto theta = [&](double t) { return 2.4 + amp * std::sin(2 * M_PI * f * t); };
  auto omega = [&](double t) { return -amp * 2 * M_PI * f * std::cos(2 * M_PI * f * t); };
  auto direct = [&](double t) { return act.level(t) * torque_monoarticular_king2006(g, theta(t), omega(t)); };
  auto rate = [&](double k, double t, double tcc) {
    const double tsec = sec_torque_lewis2011(k, theta(t), tcc);
    return -cc_velocity_lewis2011(inv, act.level(t), torque_angle_king2006(g.ta, theta(t)),
                                  differential_activation_forrester2011(g.tv.p, omega(t)), tsec);
  };
  double err[3];
  const double ks[3] = {1e3, 1e4, 1e5};
  for (int j = 0; j < 3; ++j) {
    const double k = ks[j], dt = 4e-6, tend = 0.3;
    // touchdown state: CC velocity = joint velocity (§5.4.8)
    double tcc = sec_equilibrium_theta_cc(k, theta(0), direct(0));
    double worst = 0;
    for (double t = 0; t < tend - 1e-12; t += dt) {
      // classical RK4 on d theta_cc / dt = -omega_cc
      const double k1 = rate(k, t, tcc), k2 = rate(k, t + dt / 2, tcc + dt / 2 * k1);
      const double k3 = rate(k, t + dt / 2, tcc + dt / 2 * k2), k4 = rate(k, t + dt, tcc + dt * k3);
      tcc += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      worst = std::max(worst, std::fabs(sec_torque_lewis2011(k, theta(t + dt), tcc) - direct(t + dt)));
    }
    err[j] = worst;
  }
  // the SEC torque converges to the direct torque (the worst point is the omega = 0 crossing, where
  // the direct torque's slope jumps by the factor 4.3 and the SEC smooths it over a time ~ 1/K)
  EXPECT_LT(err[1], err[0] / 1.5);
  EXPECT_LT(err[2], err[1] / 3);
  EXPECT_LT(err[2], 0.02 * 71.36);
  // and with the thesis' real SEC stiffness (208.5 N m/rad) the difference is not negligible
  EXPECT_GT(err[0], 0.1);
  RecordProperty("max_abs_error_K1e3_Nm", std::to_string(err[0]));
  RecordProperty("max_abs_error_K1e4_Nm", std::to_string(err[1]));
  RecordProperty("max_abs_error_K1e5_Nm", std::to_string(err[2]));
  std::printf("SEC vs direct, max |T_sec - T|: K=1e3 %.4g N m, K=1e4 %.4g N m, K=1e5 %.4g N m\n", err[0], err[1], err[2]);
}
