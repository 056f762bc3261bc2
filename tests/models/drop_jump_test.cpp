// The thesis drop-jump model (models/drop_jump): anatomy of the standing posture, springs at zero
// stretch, spring geometry against the named points, DOF counts of the pin variants, and energy,
// angular momentum and CoM acceleration in flight (§5.4.12 checks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "drop_jump_compliant.h"
#include "drop_jump_pin.h"
#include "drop_jump_pin_knee.h"
#include "kanegen/dynamics.h"
#include "kanegen/integrate.h"
#include "kanegen/model.h"

namespace kanegen {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a model with its parameters, zero inputs and a workspace
struct Fixture {
  explicit Fixture(const kanegen_model_abi* abi) : m(abi), d(m), p(m.default_parameters()), r(m.nr(), 0.0) {}
  Model m;
  Data d;
  std::vector<double> p, r;

  double& par(const std::string& n) {
    int i = m.parameter_index(n);
    EXPECT_GE(i, 0) << n;
    return p.at(i);
  }
  // outputs at (q, u); false when the solve for u' fails
  bool eval(const std::vector<double>& q, const std::vector<double>& u) {
    return compute_outputs(m, d, 0, q.data(), u.data(), r.data(), p.data());
  }
  double y(const std::string& n) const {
    int i = m.output_index(n);
    EXPECT_GE(i, 0) << n;
    return i >= 0 ? d.y[i] : NAN;
  }
  double dist(const std::string& a, const std::string& b) const {
    return std::hypot(y("po" + a + "_x") - y("po" + b + "_x"), y("po" + a + "_y") - y("po" + b + "_y"));
  }
  // q (or u) with the named coordinates set, the others 0
  std::vector<double> state(std::initializer_list<std::pair<const char*, double>> values, bool speeds) const {
    std::vector<double> v(speeds ? m.nu() : m.nq(), 0.0);
    for (const auto& [n, x] : values) {
      int i = speeds ? m.u_index(n) : m.q_index(n);
      if (i >= 0) v[i] = x;  // a coordinate the variant removed is skipped
    }
    return v;
  }
  // the matched stiffnesses of Table 7.10 (the listing's INPUT values are placeholders)
  void table_7_10_stiffness() {
    for (const auto& [n, v] : {std::pair<const char*, double>{"ks6", 1.6e7}, {"ks7", 6.7e5}, {"ks8", 1.3e6},
                               {"ks9", 5.6e8}, {"ks11", 2.6e10}, {"ks13", 6.5e9}, {"ks15", 4.9e7}, {"ks16", 9.1e8}})
      par(n) = v;
  }
  void no_damping() {
    for (const char* n : {"kd6", "kd7", "kd8", "kd9", "kd11", "kd13", "kd15", "kd16"}) par(n) = 0;
  }
};

// every joint angle 0 ("straight", Table 5.2), lower trunk vertical, springs unstretched
std::vector<double> standing_q(const Fixture& f) { return f.state({{"q3", kPi / 2}}, false); }

void expect_standing_anatomy(Fixture& f, const char* label) {
  std::vector<double> q = standing_q(f), u(f.m.nu(), 0.0);
  ASSERT_TRUE(f.eval(q, u));
  const double li = f.par("li"), lj = f.par("lj"), lk = f.par("lk"), ll = f.par("ll"), lr = f.par("lr");
  std::printf("%s standing: hip p16 %.4f m, mid-trunk p17 %.4f, neck p19 %.4f, head p20 %.4f (x %+.4f), "
              "shoulder p23 %.4f, elbow p25 %.4f, fingertips p27 %.4f\n",
              label, f.y("pop16_y"), f.y("pop17_y"), f.y("pop19_y"), f.y("pop20_y"), f.y("pop20_x"), f.y("pop23_y"),
              f.y("pop25_y"), f.y("pop27_y"));
  // the neck is above the hip, the whole trunk length li + lj higher (the listing's geometry gives li - lj)
  EXPECT_NEAR(f.y("pop19_y") - f.y("pop16_y"), li + lj, 1e-12);
  EXPECT_NEAR(f.y("pop19_x"), f.y("pop16_x"), 1e-12);
  EXPECT_NEAR(f.y("pop17_y"), f.y("pop16_y") + li, 1e-12);
  // the head above the neck, tilted forward (+x) by pi - AKJ
  const double tilt = kPi - f.par("AKJ");
  EXPECT_NEAR(f.y("pop20_y") - f.y("pop19_y"), lk * std::cos(tilt), 1e-12);
  EXPECT_NEAR(f.y("pop20_x") - f.y("pop19_x"), lk * std::sin(tilt), 1e-12);
  EXPECT_GT(f.y("pop20_y"), f.y("pop19_y"));
  // the shoulder on the upper trunk, below the neck, above the mid-trunk; the arm hangs straight down
  EXPECT_GT(f.y("pop23_y"), f.y("pop17_y"));
  EXPECT_LT(f.y("pop23_y"), f.y("pop19_y"));
  EXPECT_NEAR(f.y("pop23_y") - f.y("pop16_y"), f.par("shdist0"), 1e-12);  // SHDIST(0) + li above the hip
  EXPECT_NEAR(f.y("pop25_x"), f.y("pop23_x"), 1e-12);
  EXPECT_NEAR(f.y("pop25_y"), f.y("pop23_y") - ll, 1e-12);
  EXPECT_NEAR(f.y("pop27_x"), f.y("pop23_x"), 1e-12);
  EXPECT_NEAR(f.y("pop27_y"), f.y("pop25_y") - lr, 1e-12);
  // the leg straight under the trunk, the toe at the origin
  EXPECT_NEAR(f.y("pop1_y"), 0, 1e-15);
  EXPECT_NEAR(f.y("pop16_y"), f.par("la") + f.par("lc1") + f.par("le") + f.par("lg"), 1e-12);
  // the trunk wobbling mass spans both trunk segments
  EXPECT_NEAR(f.y("LTWM"), li + lj, 1e-15);
  EXPECT_NEAR(f.y("pop44_y"), f.y("pop19_y"), 1e-12);
  // the heel behind the MTP-ankle line (facing +x)
  EXPECT_LT(f.y("pop5_x"), f.y("pop3_x"));
}

TEST(DropJump, StandingPostureIsAnatomical) {
  Fixture c(kanegen_model_drop_jump_compliant()), pin(kanegen_model_drop_jump_pin());
  expect_standing_anatomy(c, "compliant");
  expect_standing_anatomy(pin, "pin");
}

TEST(DropJump, SpringsAtZeroStretchGiveZeroForce) {
  Fixture f(kanegen_model_drop_jump_compliant());
  std::vector<double> q = standing_q(f);
  // every spring unstretched but moving (u19 = 0: the 1-D mid-trunk damper is linear in u19)
  std::vector<double> u = f.state({{"u3", 0.4}, {"u4", 1}, {"u7", 0.3}, {"u8", -0.2}, {"u9", 0.1}, {"u10", 0.2},
                                   {"u11", -0.3}, {"u12", 0.1}, {"u13", 0.5}, {"u14", -0.4}, {"u15", 0.2},
                                   {"u16", 0.3}, {"u17", -0.1}, {"u18", 0.6}, {"u20", 0.2}, {"u21", -0.5},
                                   {"u26", 1.5}},
                                  true);
  ASSERT_TRUE(forward_dynamics(f.m, f.d, 0, q.data(), u.data(), f.r.data(), f.p.data()));
  for (int i = 0; i < f.m.nu(); ++i) {
    EXPECT_TRUE(std::isfinite(f.d.F[i])) << "F " << i;
    EXPECT_TRUE(std::isfinite(f.d.udot[i])) << "udot " << i;
  }
  ASSERT_TRUE(f.eval(q, u));
  for (const char* n : {"rs1", "rs3", "rs5", "rs7", "rs9", "rs10", "rsy11", "rsy13", "rsy15", "rs16", "rsz17"}) {
    EXPECT_EQ(f.y(n), 0.0) << n;  // exactly zero, not NaN
  }
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(f.y("stretch" + std::to_string(k)), 0.0) << k;
  EXPECT_EQ(f.y("PEsT"), 0.0);
  // free fall with nothing stretched and nothing moving: every point accelerates at g
  std::vector<double> u0(f.m.nu(), 0.0);
  ASSERT_TRUE(f.eval(q, u0));
  EXPECT_NEAR(f.y("aocm_y"), f.par("g"), 1e-9);
  EXPECT_NEAR(f.y("ap30_y"), f.par("g"), 1e-9);
}

TEST(DropJump, SpringGeometryMatchesThePoints) {
  // the hand-written r and d|r|/dt of the wobbling-mass springs and the stretches against the points
  Fixture f(kanegen_model_drop_jump_compliant());
  f.par("epsr") = 0;  // exact eq 5.1 rate at r != 0
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> q(f.m.nq()), u(f.m.nu());
  for (int i = 0; i < f.m.nq(); ++i) {
    bool translation = (i >= 6 && i <= 20);
    q[i] = translation ? 0.02 * U(rng) : U(rng);
    u[i] = translation ? 0.3 * U(rng) : 2 * U(rng);
  }
  const char* pairs[10][2] = {{"p9", "p35"},  {"p11", "p37"}, {"p13", "p39"}, {"p15", "p41"}, {"p16", "p43"},
                              {"p19", "p44"}, {"p7", "p9"},   {"p11", "p13"}, {"p15", "p16"}, {"p21", "p23"}};
  ASSERT_TRUE(f.eval(q, u));
  std::vector<double> stretch(10), rate(10);
  for (int k = 0; k < 10; ++k) {
    stretch[k] = f.y("stretch" + std::to_string(k + 1));
    rate[k] = f.y("velocity" + std::to_string(k + 1));
    EXPECT_NEAR(stretch[k], f.dist(pairs[k][0], pairs[k][1]), 1e-13) << "stretch" << k + 1;
  }
  EXPECT_NEAR(f.y("LTWM"), f.dist("p16", "p19"), 1e-13);
  // d|r|/dt by central differences along q' = u
  const double h = 1e-6;
  std::vector<double> qp = q, qm = q;
  for (int i = 0; i < f.m.nq(); ++i) {
    qp[i] += h * u[i];
    qm[i] -= h * u[i];
  }
  std::vector<double> sp(10), sm(10);
  ASSERT_TRUE(f.eval(qp, u));
  for (int k = 0; k < 10; ++k) sp[k] = f.dist(pairs[k][0], pairs[k][1]);
  ASSERT_TRUE(f.eval(qm, u));
  for (int k = 0; k < 10; ++k) sm[k] = f.dist(pairs[k][0], pairs[k][1]);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(rate[k], (sp[k] - sm[k]) / (2 * h), 1e-7) << "velocity" << k + 1;
}

TEST(DropJump, PinVariantsDropTheTranslationCoordinates) {
  Fixture c(kanegen_model_drop_jump_compliant()), pin(kanegen_model_drop_jump_pin()),
      knee(kanegen_model_drop_jump_pin_knee());
  EXPECT_EQ(c.m.nq(), 27);
  EXPECT_EQ(c.m.nu(), 27);
  EXPECT_EQ(pin.m.nq(), 18);
  EXPECT_EQ(pin.m.nu(), 18);
  EXPECT_EQ(knee.m.nq(), 25);
  for (int k = 13; k <= 21; ++k) EXPECT_LT(pin.m.q_index("q" + std::to_string(k)), 0) << k;
  for (const char* n : {"q1", "q3", "q4", "q12", "q22", "q26", "q27"}) EXPECT_GE(pin.m.q_index(n), 0) << n;
  EXPECT_LT(knee.m.q_index("q15"), 0);
  EXPECT_LT(knee.m.q_index("q16"), 0);
  EXPECT_GE(knee.m.q_index("q13"), 0);
  // the frozen joints' stretches read zero
  EXPECT_GE(pin.m.output_index("stretch7"), 0);
  EXPECT_GE(knee.m.output_index("stretch8"), 0);
  EXPECT_GE(knee.m.output_index("stretch7"), 0);
  EXPECT_EQ(pin.m.nr(), c.m.nr());
  EXPECT_EQ(pin.m.np(), c.m.np());
}

// a pin variant is the compliant model with the frozen coordinates at 0: its M and F are the
// compliant model's rows and columns of the free speeds at zero translation (random states)
void check_variant_is_restriction(const kanegen_model_abi* variant_abi, const char* label) {
  Fixture c(kanegen_model_drop_jump_compliant()), v(variant_abi);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(-0.6, 0.6);
  double worst_M = 0, worst_F = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> qv(v.m.nq()), uv(v.m.nu()), rv(v.m.nr());
    for (auto& x : qv) x = U(rng);
    for (auto& x : uv) x = U(rng);
    for (auto& x : rv) x = 100 * U(rng);
    // the same state in the compliant model: frozen coordinates and speeds 0
    std::vector<double> qc(c.m.nq(), 0.0), uc(c.m.nu(), 0.0);
    std::vector<int> map(v.m.nu());
    for (int i = 0; i < v.m.nq(); ++i) qc[c.m.q_index(v.m.q_names()[i])] = qv[i];
    for (int i = 0; i < v.m.nu(); ++i) uc[map[i] = c.m.u_index(v.m.u_names()[i])] = uv[i];
    c.r = rv;
    v.r = rv;
    ASSERT_TRUE(forward_dynamics(c.m, c.d, 0, qc.data(), uc.data(), c.r.data(), c.p.data()));
    ASSERT_TRUE(forward_dynamics(v.m, v.d, 0, qv.data(), uv.data(), v.r.data(), v.p.data()));
    double sM = c.d.M.cwiseAbs().maxCoeff(), sF = c.d.F.cwiseAbs().maxCoeff();
    for (int i = 0; i < v.m.nu(); ++i) {
      worst_F = std::max(worst_F, std::fabs(v.d.F[i] - c.d.F[map[i]]) / sF);
      for (int j = 0; j < v.m.nu(); ++j)
        worst_M = std::max(worst_M, std::fabs(v.d.M(i, j) - c.d.M(map[i], map[j])) / sM);
    }
  }
  std::printf("%s vs compliant restricted: worst relative difference M %.2e, F %.2e\n", label, worst_M, worst_F);
  EXPECT_LE(worst_M, 1e-12);
  EXPECT_LE(worst_F, 1e-12);
}

TEST(DropJump, PinVariantsAreTheCompliantModelWithTranslationsFrozen) {
  check_variant_is_restriction(kanegen_model_drop_jump_pin(), "pin");
  check_variant_is_restriction(kanegen_model_drop_jump_pin_knee(), "pin_knee");
}

// flight from a landing-like posture, gravity on, torques, ground forces and damping zero:
// total energy, angular momentum about the CoM and CoM acceleration = g (§5.4.12)
void check_flight(const kanegen_model_abi* abi, const char* label) {
  Fixture f(abi);
  f.no_damping();
  f.table_7_10_stiffness();
  // fast mid-trunk and shoulder motion (u19, u26): the listing's V2PTS velocities lose energy here
  std::vector<double> q0 = f.state({{"q2", 1.0}, {"q3", 1.4302}, {"q22", 0.3}, {"q23", -1.8}, {"q24", 0.7},
                                    {"q25", -0.6}, {"q26", 0.5}, {"q27", 0.8}, {"q7", 0.004}, {"q10", -0.003},
                                    {"q11", 0.005}, {"q13", 0.002}, {"q16", -0.001}, {"q19", 0.01}, {"q21", 0.002}},
                                   false);
  std::vector<double> u0 = f.state({{"u1", 0.6089}, {"u2", -3.6818}, {"u3", -0.5252}, {"u4", 1.0}, {"u5", -0.8},
                                    {"u6", 0.5}, {"u19", 0.8}, {"u22", 1.0}, {"u23", -2.0}, {"u24", 2.0},
                                    {"u25", -1.0}, {"u26", 3.0}, {"u27", 2.0}, {"u14", 0.1}, {"u20", -0.1}},
                                   true);
  IntegratorOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-13;
  double e0 = 0, h0 = 0, scale = 0, worst_e = 0, worst_h = 0, worst_a = 0;
  auto sample = [&](double t, const double* q, const double* u) {
    EXPECT_TRUE(compute_outputs(f.m, f.d, t, q, u, f.r.data(), f.p.data()));
    double e = f.y("TENERGY"), h = f.y("AMOM_z");
    if (t == 0) {
      e0 = e;
      h0 = h;
      scale = f.y("KECM") + std::fabs(f.y("PECM")) + f.y("PEsT");
      std::printf("%s flight: E0 = %.6f J (kinetic %.3f, gravity %.3f, springs %.6f), H0 = %.6f\n", label, e,
                  f.y("KECM"), f.y("PECM"), f.y("PEsT"), h);
    }
    worst_e = std::max(worst_e, std::fabs(e - e0) / scale);
    worst_h = std::max(worst_h, std::fabs(h - h0) / std::max(std::fabs(h0), 1.0));
    worst_a = std::max(worst_a, std::hypot(f.y("aocm_x"), f.y("aocm_y") - f.par("g")));
    return true;
  };
  IntegrationStats st = integrate(f.m, q0, u0, f.p, 0, 0.05, 0.001, o, sample);
  std::printf("%s flight 0.05 s: relative energy drift %.2e, angular momentum drift %.2e, |a_cm - g| %.2e "
              "(%ld steps, %ld rhs)\n",
              label, worst_e, worst_h, worst_a, st.steps, st.rhs_evaluations);
  EXPECT_LE(worst_e, 1e-8);
  EXPECT_LE(worst_h, 1e-8);
  EXPECT_LE(worst_a, 1e-8);
}

TEST(DropJump, CompliantFlightConservesEnergy) { check_flight(kanegen_model_drop_jump_compliant(), "compliant"); }
TEST(DropJump, PinFlightConservesEnergy) { check_flight(kanegen_model_drop_jump_pin(), "pin"); }
TEST(DropJump, PinKneeFlightConservesEnergy) { check_flight(kanegen_model_drop_jump_pin_knee(), "pin_knee"); }

}  // namespace
}  // namespace kanegen
