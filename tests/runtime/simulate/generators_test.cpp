// the fifteen torque generators of the thesis scenario wired to its joints (§7.5.1, Table 5.5): as
// the scenario files resolve them (models/drop_jump/data/torque_generators.toml, joints.toml)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "thesis_scenario.h"

using namespace kanegen::biomech;

namespace {
constexpr double kPi = 3.14159265358979323846;

// the thesis generator set; joints in the scenario's order mtp, ankle, knee, hip, shoulder, elbow
GeneratorSet thesis_generators() { return kanegen::simulate::testing::compliant()->sim.actuators.generators; }
// standing upright: sole flat (MTP-ankle line at thetarfoot = 0.888189 above the sole), shank, thigh
// and trunk vertical, arms hanging straight (docs/biomech.md)
const double kStand[6] = {-0.888189, 0.888189 - kPi / 2, 0.0, 0.0, 0.0, 0.0};
}  // namespace

TEST(Generators, FifteenInThesisOrderOnTheirJoints) {
  const GeneratorSet set = thesis_generators();
  const char* names[] = {"mtp_flexion", "mtp_extension", "ankle_dorsiflexion", "ankle_plantar_flexion_monoarticular",
                         "ankle_plantar_flexion_biarticular", "knee_flexion_monoarticular", "knee_flexion_biarticular",
                         "knee_extension_monoarticular", "knee_extension_biarticular", "hip_flexion_monoarticular",
                         "hip_extension_monoarticular", "shoulder_flexion", "shoulder_extension", "elbow_flexion",
                         "elbow_extension"};
  ASSERT_EQ(set.generators.size(), 15u);
  for (int i = 0; i < 15; ++i) EXPECT_EQ(set.generators[i].name, names[i]);
  // a few table values as loaded
  EXPECT_DOUBLE_EQ(set.generators[set.index("knee_extension_monoarticular")].f.tv.p.t0_nm, 526.06);
  EXPECT_DOUBLE_EQ(set.generators[set.index("elbow_extension")].f.ta.k2, 0.52);
  EXPECT_DOUBLE_EQ(set.generators[set.index("mtp_extension")].f.tv.p.omega_c, 4.58);
  EXPECT_DOUBLE_EQ(set.generators[set.index("knee_flexion_biarticular")].r, 0.68);
  EXPECT_DOUBLE_EQ(set.generators[set.index("ankle_plantar_flexion_biarticular")].sec_stiffness, 408.0);
  // joints by name through the scenario's [[joint]] table
  EXPECT_EQ(set.generators[set.index("mtp_flexion")].primary.joint, 0);
  EXPECT_EQ(set.generators[set.index("knee_flexion_biarticular")].secondary.joint, 3);
  EXPECT_EQ(set.generators[set.index("elbow_extension")].primary.joint, 5);
}

// Appendix 5 as the scenario reads it
TEST(Generators, AppendixFiveActivations) {
  const auto sc = kanegen::simulate::testing::compliant();
  const GeneratorSet& set = sc->sim.actuators.generators;
  ASSERT_EQ(sc->sim.actuators.activations.size(), 15u);
  // hip monoarticular extension: a0 0.424, a1 0.990, a2 0.629, ts1 -0.01, tr1 0.103, tp 0.280, tr2 0.277
  const auto& h = sc->sim.actuators.activations[set.index("hip_extension_monoarticular")].quintic;
  EXPECT_DOUBLE_EQ(h.a1, 0.990);
  EXPECT_NEAR(h.ts2(), -0.01 + 0.103 + 0.280, 1e-15);
  // the last row, elbow extension: 0.261 0.629 0.825 0.087 0.339 0.159 0.203
  const auto& e = sc->sim.actuators.activations[set.index("elbow_extension")].quintic;
  EXPECT_DOUBLE_EQ(e.a0, 0.261);
  EXPECT_DOUBLE_EQ(e.a2, 0.825);
  EXPECT_DOUBLE_EQ(e.tr1, 0.339);
  EXPECT_NEAR(e.ts2(), 0.087 + 0.339 + 0.159, 1e-15);
}

TEST(Generators, AnglesAtStandingPosture) {
  const GeneratorSet set = thesis_generators();
  double zero[6] = {0, 0, 0, 0, 0, 0}, th[15], om[15];
  generator_kinematics(set, kStand, zero, th, om);
  // anatomical angles standing: m = 129.1 deg, a = 90 deg (ankle angle from the sole line, Table 7.5),
  // k = h = 180 deg, s = 0, e = 180 deg
  const double m = kPi - 0.888189, a = kPi / 2;
  EXPECT_NEAR(th[set.index("mtp_flexion")], m, 1e-12);
  EXPECT_NEAR(th[set.index("mtp_extension")], 2 * kPi - m, 1e-12);
  EXPECT_NEAR(th[set.index("ankle_dorsiflexion")], a, 1e-12);
  EXPECT_NEAR(th[set.index("ankle_plantar_flexion_monoarticular")], kPi - a, 1e-12);
  EXPECT_NEAR(th[set.index("ankle_plantar_flexion_biarticular")], kPi - a + 0.15 * kPi, 1e-12);
  EXPECT_NEAR(th[set.index("knee_flexion_monoarticular")], kPi, 1e-12);
  EXPECT_NEAR(th[set.index("knee_flexion_biarticular")], kPi + 0.68 * kPi, 1e-12);
  EXPECT_NEAR(th[set.index("knee_extension_monoarticular")], 0.0, 1e-12);
  EXPECT_NEAR(th[set.index("knee_extension_biarticular")], 0.51 * kPi, 1e-12);
  EXPECT_NEAR(th[set.index("hip_flexion_monoarticular")], kPi, 1e-12);
  EXPECT_NEAR(th[set.index("hip_extension_monoarticular")], kPi, 1e-12);
  EXPECT_NEAR(th[set.index("shoulder_flexion")], kPi, 1e-12);
  EXPECT_NEAR(th[set.index("shoulder_extension")], 0.0, 1e-12);
  EXPECT_NEAR(th[set.index("elbow_flexion")], kPi, 1e-12);
  EXPECT_NEAR(th[set.index("elbow_extension")], 0.0, 1e-12);
  for (double w : om) EXPECT_EQ(w, 0.0);
  // isometric maximal torque of the knee flexors standing, by hand (Table 6.5 mono)
  const TorqueGenerator& kf = set.generators[set.index("knee_flexion_monoarticular")];
  const double a0 = 0.67 + 0.33 / (1 + std::exp(1.40 / 1.00));
  EXPECT_NEAR(generator_max_torque(kf, kPi, 0.0), 215.74 * a0 * (1 - 0.83 * (kPi - 2.57) * (kPi - 2.57)), 1e-9);
}

TEST(Generators, VelocitiesPositiveWhenConcentric) {
  const GeneratorSet set = thesis_generators();
  double th[15], om[15];
  // knee extending (q_knee decreasing) and hip extending (q_hip increasing), nothing else moving
  const double u[6] = {0, 0, -2.0, 1.5, 0, 0};
  generator_kinematics(set, kStand, u, th, om);
  EXPECT_NEAR(om[set.index("knee_extension_monoarticular")], 2.0, 1e-15);    // concentric
  EXPECT_NEAR(om[set.index("knee_flexion_monoarticular")], -2.0, 1e-15);     // eccentric
  EXPECT_NEAR(om[set.index("hip_extension_monoarticular")], 1.5, 1e-15);     // concentric
  EXPECT_NEAR(om[set.index("hip_flexion_monoarticular")], -1.5, 1e-15);      // eccentric
  // rectus femoris: knee extension shortens it, hip extension lengthens it
  EXPECT_NEAR(om[set.index("knee_extension_biarticular")], 2.0 - 0.51 * 1.5, 1e-15);
  // hamstrings: knee extension lengthens, hip extension shortens
  EXPECT_NEAR(om[set.index("knee_flexion_biarticular")], -2.0 + 0.68 * 1.5, 1e-15);
  // gastrocnemius: knee extension lengthens it
  EXPECT_NEAR(om[set.index("ankle_plantar_flexion_biarticular")], 0.15 * -2.0, 1e-15);
}

TEST(Generators, TorquesBackToJointsConservePower) {
  GeneratorSet set = thesis_generators();
  EXPECT_DOUBLE_EQ(set.bilateral_factor, 1.0);  // the data's decision (docs/biomech.md "Both legs")
  set.bilateral_factor = 2.0;                   // a factor other than 1, so that it shows below
  // each generator alone: sign and secondary action
  auto alone = [&](const char* name, double t, double* tau) {
    double T[15] = {};
    T[set.index(name)] = t;
    std::fill(tau, tau + 6, 0.0);
    add_joint_torques(set, T, tau);
  };
  double tau[6];
  // one limb's torque T gives bilateral_factor x T at the joints of the combined-limb model
  const double f = set.bilateral_factor;
  alone("knee_extension_monoarticular", 100 / f, tau);
  EXPECT_DOUBLE_EQ(tau[2], -100);  // extends: q_knee decreases
  alone("knee_flexion_biarticular", 100 / f, tau);
  EXPECT_DOUBLE_EQ(tau[2], 100);
  EXPECT_DOUBLE_EQ(tau[3], 68);    // hip extension r T (§6.5.3)
  alone("knee_extension_biarticular", 100 / f, tau);
  EXPECT_DOUBLE_EQ(tau[3], -51);   // hip flexion r T
  alone("ankle_plantar_flexion_biarticular", 100 / f, tau);
  EXPECT_DOUBLE_EQ(tau[1], 100);
  EXPECT_DOUBLE_EQ(tau[2], 0);     // no knee action (§7.5.1)
  alone("ankle_dorsiflexion", 100 / f, tau);
  EXPECT_DOUBLE_EQ(tau[1], -100);
  alone("mtp_extension", 10 / f, tau);
  EXPECT_DOUBLE_EQ(tau[0], 10);
  alone("shoulder_flexion", 10 / f, tau);
  EXPECT_DOUBLE_EQ(tau[4], 10);
  alone("elbow_extension", 10 / f, tau);
  EXPECT_DOUBLE_EQ(tau[5], -10);
  // power: tau . u = f sum T omega, except the gastrocnemius' unapplied knee share
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    double q[6], u[6], act[15], th[15], om[15], T[15];
    for (int j = 0; j < 6; ++j) q[j] = kStand[j] + 0.5 * d(rng), u[j] = 3 * d(rng);
    for (double& a : act) a = 0.5 + 0.5 * d(rng);
    std::fill(tau, tau + 6, 0.0);
    net_joint_torques_direct(set, act, q, u, tau, T);
    generator_kinematics(set, q, u, th, om);
    double p_joint = 0, p_gen = 0;
    for (int j = 0; j < 6; ++j) p_joint += tau[j] * u[j];
    for (int i = 0; i < 15; ++i) {
      EXPECT_NEAR(T[i], act[i] * generator_max_torque(set.generators[i], th[i], om[i]), 1e-9);
      p_gen += T[i] * om[i];
    }
    const std::size_t g = set.index("ankle_plantar_flexion_biarticular");
    p_gen -= T[g] * 0.15 * (-(-1.0) * u[2]);  // its knee share r*omega_S, omega_S = -gain_S u_knee
    EXPECT_NEAR(p_joint, f * p_gen, 1e-8 * (1 + std::fabs(p_gen)));
  }
}

TEST(Generators, SecFormulationStartsAtDirectTorque) {
  const GeneratorSet set = thesis_generators();
  const auto sc = kanegen::simulate::testing::compliant();
  double act[15], tcc[15], rate[15], Td[15], Ts[15], tau_d[6] = {}, tau_s[6] = {};
  for (int i = 0; i < 15; ++i) act[i] = sc->sim.actuators.activations[i].level(0.0);
  const double q[6] = {-0.6, -0.35, 0.6, -0.7, 0.3, 0.4}, u[6] = {0.5, -4.0, 6.0, -3.0, 1.0, 0.5};
  sec_initial_theta_cc(set, act, q, u, tcc);
  net_joint_torques_direct(set, act, q, u, tau_d, Td);
  net_joint_torques_sec(set, act, q, u, tcc, tau_s, rate, Ts);
  double th[15], om[15];
  generator_kinematics(set, q, u, th, om);
  for (int i = 0; i < 15; ++i) {
    EXPECT_NEAR(Ts[i], Td[i], 1e-9 * (1 + std::fabs(Td[i])));
    // at the touchdown equilibrium the CC moves with the joint 
    // (a generator with zero capacity there, T_theta clipped to 0, carries no torque at any velocity)
    if (Td[i] != 0.0) EXPECT_NEAR(-rate[i], om[i], 1e-8 * (1 + std::fabs(om[i]))) << set.generators[i].name;
  }
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(tau_s[j], tau_d[j], 1e-8);
}
