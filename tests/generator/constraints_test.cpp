// Constraints held by dependent speeds (generator/src/constraints.cpp): a rolling disc's steady
// turning against its closed form, the four-bar's consistent initial configuration, Kane's
// equations in the independent speeds against the full ones projected, and model errors.
#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "constraint_models.h"
#include "kanegen/gen/constraints.h"
#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"

namespace kanegen::gen {
namespace {

struct Derived {
  System system;
  Equations equations;
};
Derived derive(const std::string& text, const std::string& name) {
  Derived d;
  d.system = build_system(load_model_spec_from_string(text, name));
  d.equations = kanes_method(d.system);
  reduce_to_independent_speeds(d.system, d.equations);
  return d;
}

// u' (independent speeds) at a state, from M u' = F evaluated by GiNaC
std::vector<double> accelerations(const Derived& d, const std::vector<double>& q, const std::vector<double>& u) {
  const size_t n = d.system.u.size();
  auto e = testing::evaluate(d.system, d.equations, 0, q, u, std::vector<double>(n, 0), {}, d.system.p_defaults);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd F(n);
  for (size_t i = 0; i < n; ++i) {
    F(i) = e.F[i];
    for (size_t j = 0; j < n; ++j) M(i, j) = e.M[i * n + j];
  }
  Eigen::VectorXd a = M.ldlt().solve(F);
  return {a.data(), a.data() + n};
}

// Steady turning of a thin disc (A = m r^2/4 about a diameter, B = m r^2/2 about its axis), lean
// phi, heading rate W, spin w about the axis (total): the centre moves at r w along the heading on
// a circle, and the moment of the contact force about the centre turns the angular momentum,
//   A W^2 sin(phi) cos(phi) - (B + m r^2) W w cos(phi) - m g r sin(phi) = 0
// (Euler's equations about the centre with Newton's for the contact force).
TEST(Constraints, RollingDiscSteadyTurningAgreesWithClosedForm) {
  Derived d = derive(testing::kRollingDisc, "disc.toml");
  const System& s = d.system;
  ASSERT_EQ(s.u_names, (std::vector<std::string>{"u_psi", "u_phi", "u_theta"}));
  ASSERT_EQ(s.u_dependent_names, (std::vector<std::string>{"u_x", "u_y"}));
  const double m = 2, r = 0.3, g = 9.81, A = m * r * r / 4, B = m * r * r / 2;
  for (double phi : {0.2, -0.5, 0.9})
    for (double W : {1.5, -3.0}) {
      double w = (A * W * W * std::sin(phi) * std::cos(phi) - m * g * r * std::sin(phi)) / ((B + m * r * r) * W * std::cos(phi));
      double spin = w - W * std::sin(phi);  // theta' relative to the leaned frame
      std::vector<double> q{0.3, -0.2, 0.7, phi, 1.1};
      auto a = accelerations(d, q, {W, 0, spin});
      for (double x : a) EXPECT_NEAR(x, 0, 1e-11) << "phi " << phi << " W " << W;
      // a different spin is not steady: the lean accelerates
      auto b = accelerations(d, q, {W, 0, spin + 0.5});
      EXPECT_GT(std::fabs(b[1]), 1e-3);
    }
}

// the contact point does not slip: it moves along the heading at r times the spin relative to the
// leaned frame (the geometric contact point, which the disc's rim passes through), never sideways
TEST(Constraints, RollingDiscDependentSpeedsKeepTheContactFromSlipping) {
  Derived d = derive(testing::kRollingDisc, "disc.toml");
  const System& s = d.system;
  const double r = 0.3, psi = 0.4, spin = 5.0;
  std::vector<double> q{0, 0, psi, 0.3, 0}, u{0.7, -0.2, spin};
  auto e = testing::evaluate(s, d.equations, 0, q, u, {0, 0, 0}, {}, s.p_defaults);
  EXPECT_NEAR(e.G[0] * std::cos(psi) + e.G[1] * std::sin(psi), r * spin, 1e-12);
  EXPECT_NEAR(-e.G[0] * std::sin(psi) + e.G[1] * std::cos(psi), 0, 1e-12);
}

TEST(Constraints, FourBarInitialConfigurationIsConsistent) {
  Derived d = derive(testing::kFourBar, "four_bar.toml");
  const System& s = d.system;
  ASSERT_EQ(s.u_names, (std::vector<std::string>{"u1"}));
  const auto& q = s.q_initial;
  EXPECT_EQ(q[0], 0.5);  // the independent coordinate as given
  double ex = 0.4 * std::cos(q[0]) + std::cos(q[0] + q[1]) - 1 - 0.8 * std::cos(q[2]);
  double ey = 0.4 * std::sin(q[0]) + std::sin(q[0] + q[1]) - 0.8 * std::sin(q[2]);
  EXPECT_LT(std::hypot(ex, ey), 1e-13);
  EXPECT_GT(std::fabs(q[1] - 0.9) + std::fabs(q[2] - 1.9), 1e-3);  // the guesses were corrected
}

// the four-bar's reduced equations against the full ones projected onto the admissible motions:
// with u = C u1 (C from the loop's velocity constraints), C^T M C u1' = C^T (F - M Cdot u1)
TEST(Constraints, FourBarReducedEquationsAreTheProjection) {
  Derived d = derive(testing::kFourBar, "four_bar.toml");
  System full = build_system(load_model_spec_from_string(testing::kFourBar, "four_bar.toml"));
  Equations eq = kanes_method(full);
  const double l1 = 0.4, l2 = 1.0, l3 = 0.8;
  std::vector<double> q = d.system.q_initial;
  // velocities of the loop: J [u1 u2 u3] = 0 with u2, u3 dependent (the closure's Jacobian)
  const double a = q[0], b = q[0] + q[1], c = q[2];
  Eigen::Matrix<double, 2, 3> J;
  J << -l1 * std::sin(a) - l2 * std::sin(b), -l2 * std::sin(b), l3 * std::sin(c),
      l1 * std::cos(a) + l2 * std::cos(b), l2 * std::cos(b), -l3 * std::cos(c);
  Eigen::Vector2d k = -J.rightCols<2>().inverse() * J.col(0);
  Eigen::Vector3d C(1, k(0), k(1));
  const double u1 = 1.3;
  // the dependent speeds' rates at u1' = 0, by differencing the constraint along the motion
  auto dependent = [&](const std::vector<double>& qq) {
    const double a2 = qq[0], b2 = qq[0] + qq[1], c2 = qq[2];
    Eigen::Matrix<double, 2, 3> Jq;
    Jq << -l1 * std::sin(a2) - l2 * std::sin(b2), -l2 * std::sin(b2), l3 * std::sin(c2),
        l1 * std::cos(a2) + l2 * std::cos(b2), l2 * std::cos(b2), -l3 * std::cos(c2);
    Eigen::Vector2d kk = -Jq.rightCols<2>().inverse() * Jq.col(0);
    return Eigen::Vector3d(1, kk(0), kk(1));
  };
  const double h = 1e-6;
  std::vector<double> qp = q, qm = q;
  for (int i = 0; i < 3; ++i) qp[i] += h * C(i) * u1, qm[i] -= h * C(i) * u1;
  Eigen::Vector3d Cdot = (dependent(qp) - dependent(qm)) / (2 * h);
  std::vector<double> u{u1, C(1) * u1, C(2) * u1};
  auto e = testing::evaluate(full, eq, 0, q, u, {0, 0, 0}, {}, full.p_defaults);
  Eigen::Matrix3d M;
  Eigen::Vector3d F;
  for (int i = 0; i < 3; ++i) {
    F(i) = e.F[i];
    for (int j = 0; j < 3; ++j) M(i, j) = e.M[i * 3 + j];
  }
  double Mr = C.dot(M * C), Fr = C.dot(F - M * Cdot * u1);
  auto r = testing::evaluate(d.system, d.equations, 0, q, {u1}, {0}, {}, d.system.p_defaults);
  EXPECT_NEAR(r.M[0], Mr, 1e-10 * std::fabs(Mr));
  EXPECT_NEAR(r.F[0], Fr, 1e-6 * (std::fabs(Fr) + 1));
}

std::string error_of(const std::string& text) {
  try {
    derive(text, "bad.toml");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

std::string with_constraint(const std::string& base, const std::string& constraint) {
  std::string t = base;
  return t + constraint;
}

TEST(Constraints, ErrorsAreLocated) {
  EXPECT_NE(error_of(with_constraint(testing::kFourBar, R"(
[[constraint]]
name = "bad"
type = "motion"
expr = "u1*u2"
speeds = ["u1"]
)")).find("bad.toml:"), std::string::npos);
  std::string twice = error_of(with_constraint(testing::kFourBar, R"(
[[constraint]]
name = "again"
type = "motion"
expr = "u2 - u1"
speeds = ["u2"]
)"));
  EXPECT_NE(twice.find("already the dependent speed of constraint 'closure_x'"), std::string::npos) << twice;
  std::string unknown = error_of(with_constraint(testing::kRollingDisc, R"(
[[constraint]]
name = "other"
type = "rolling"
body = "wheel"
radius = "r"
speeds = ["u_psi", "u_phi"]
)"));
  EXPECT_NE(unknown.find("bad.toml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown body 'wheel'"), std::string::npos) << unknown;
  std::string count = error_of(with_constraint(testing::kRollingDisc, R"(
[[constraint]]
name = "other"
type = "rolling"
body = "disc"
radius = "r"
speeds = ["u_psi"]
)"));
  EXPECT_NE(count.find("names 2 (in-plane) or 3 (and normal) dependent speeds"), std::string::npos) << count;
  std::string key = error_of(with_constraint(testing::kRollingDisc, R"(
[[constraint]]
name = "other"
type = "motion"
expr = "u_psi"
speeds = ["u_psi"]
radius = "r"
)"));
  EXPECT_NE(key.find("'radius' does not apply to a motion constraint"), std::string::npos) << key;
  // rows that do not determine their speeds, at the constraint
  std::string none = error_of(R"(
[[coordinate]]
name = "x1"
[[coordinate]]
name = "x2"
[[body]]
name = "A"
mass = "1"
[[body]]
name = "B"
mass = "1"
[[joint]]
name = "a"
type = "slider"
parent = "N"
child = "A"
axis = "x"
coordinate = "x1"
[[joint]]
name = "b"
type = "slider"
parent = "N"
child = "B"
axis = "y"
coordinate = "x2"
[[constraint]]
name = "stop"
type = "motion"
expr = "u_x1"
speeds = ["u_x2"]
)");
  EXPECT_NE(none.find("bad.toml:"), std::string::npos) << none;
  EXPECT_NE(none.find("the dependent speed 'u_x2' is in none of the velocity constraints"), std::string::npos) << none;
  std::string same = error_of(with_constraint(testing::kFourBar, R"(
[[constraint]]
name = "crank"
type = "motion"
expr = "u1 - 2*u1"
speeds = ["u1"]
)"));
  EXPECT_NE(same.find("leave no independent speed"), std::string::npos) << same;
}

}  // namespace
}  // namespace kanegen::gen
