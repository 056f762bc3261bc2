// Linearisation (generator/src/linearize.cpp): a damped pendulum against its closed form, a
// double pendulum away from equilibrium and the four-bar on its constraint manifold against
// finite differences of the equations of motion (a second path: GiNaC's evaluation, no
// derivatives).
#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "constraint_models.h"
#include "kanegen/gen/constraints.h"
#include "kanegen/gen/linearize.h"
#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"

namespace kanegen::gen {
namespace {

const char* kPendulum = R"(
name = "pendulum"
gravity = ["0", "-g", "0"]
[[parameter]]
name = "m"
value = 1.5
[[parameter]]
name = "l"
value = 0.7
[[parameter]]
name = "g"
value = 9.81
[[parameter]]
name = "c"
value = 0.3
[[coordinate]]
name = "q1"
[[input]]
name = "T"
[[body]]
name = "A"
mass = "m"
mass_centre = ["0", "-l", "0"]
[[joint]]
name = "pin"
type = "pin"
parent = "N"
child = "A"
axis = "z"
coordinate = "q1"
[[torque]]
name = "drive"
body = "A"
vector = ["0", "0", "T - c*u1"]
)";

const char* kDoublePendulum = R"(
name = "double_pendulum"
gravity = ["0", "-g", "0"]
[[parameter]]
name = "g"
value = 9.81
[[coordinate]]
name = "q1"
[[coordinate]]
name = "q2"
[[body]]
name = "A"
mass = "1.2"
mass_centre = ["0", "-0.5", "0"]
inertia = { zz = "0.05" }
[[body]]
name = "B"
mass = "0.8"
mass_centre = ["0", "-0.4", "0"]
inertia = { zz = "0.02" }
[[joint]]
name = "j1"
type = "pin"
parent = "N"
child = "A"
axis = "z"
coordinate = "q1"
[[joint]]
name = "j2"
type = "pin"
parent = "A"
child = "B"
location = ["0", "-1", "0"]
axis = "z"
coordinate = "q2"
)";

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

OperatingPoint point(const System& s, std::vector<double> q, std::vector<double> u, std::vector<double> r = {}) {
  OperatingPoint at;
  at.q = std::move(q);
  at.u = std::move(u);
  at.r = r.empty() ? std::vector<double>(s.r.size(), 0.0) : std::move(r);
  at.p = s.p_defaults;
  return at;
}

// (q', u') from GiNaC's evaluation of the equations
Eigen::VectorXd rates(const Derived& d, const std::vector<double>& q, const std::vector<double>& u,
                      const std::vector<double>& r) {
  const size_t n = d.system.u.size(), nq = d.system.q.size();
  auto e = testing::evaluate(d.system, d.equations, 0, q, u, std::vector<double>(n, 0), r, d.system.p_defaults);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd F(n), out(nq + n);
  for (size_t i = 0; i < n; ++i) {
    F(i) = e.F[i];
    for (size_t j = 0; j < n; ++j) M(i, j) = e.M[i * n + j];
  }
  for (size_t i = 0; i < nq; ++i) out(i) = e.G[i];
  out.tail(n) = M.lu().solve(F);
  return out;
}

TEST(Linearize, DampedPendulumAgreesWithClosedForm) {
  Derived d = derive(kPendulum, "pendulum.toml");
  const double m = 1.5, l = 0.7, g = 9.81, c = 0.3;
  Linearization lin = linearize(d.system, d.equations, point(d.system, {0}, {0}));
  ASSERT_EQ(lin.A.size(), 2u);
  EXPECT_NEAR(lin.M[0][0], m * l * l, 1e-14);
  EXPECT_NEAR(lin.C[0][0], c, 1e-14);
  EXPECT_NEAR(lin.K[0][0], m * g * l, 1e-13);
  EXPECT_NEAR(lin.H[0][0], 1, 1e-15);
  EXPECT_EQ(lin.A[0][0], 0);
  EXPECT_EQ(lin.A[0][1], 1);
  EXPECT_NEAR(lin.A[1][0], -g / l, 1e-13);
  EXPECT_NEAR(lin.A[1][1], -c / (m * l * l), 1e-14);
  EXPECT_NEAR(lin.B[1][0], 1 / (m * l * l), 1e-14);
  // s^2 + (c / m l^2) s + g / l = 0
  const double zeta = c / (2 * m * l * l), wd = std::sqrt(g / l - zeta * zeta);
  ASSERT_EQ(lin.eigenvalues.size(), 2u);
  EXPECT_NEAR(lin.eigenvalues[0].real(), -zeta, 1e-13);
  EXPECT_NEAR(lin.eigenvalues[0].imag(), -wd, 1e-13);
  EXPECT_NEAR(lin.eigenvalues[1].imag(), wd, 1e-13);
  // upside down: unstable, K = -m g l
  Linearization up = linearize(d.system, d.equations, point(d.system, {M_PI}, {0}));
  EXPECT_NEAR(up.K[0][0], -m * g * l, 1e-12);
}

TEST(Linearize, DoublePendulumAwayFromEquilibriumAgreesWithFiniteDifferences) {
  Derived d = derive(kDoublePendulum, "double_pendulum.toml");
  std::vector<double> q{0.4, -0.7}, u{1.1, 0.3};
  Linearization lin = linearize(d.system, d.equations, point(d.system, q, u));
  Eigen::VectorXd x0 = rates(d, q, u, {});
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(lin.udot[i], x0(2 + i), 1e-12);
  const double h = 1e-6;
  for (int j = 0; j < 4; ++j) {
    std::vector<double> qp = q, qm = q, up = u, um = u;
    (j < 2 ? qp[j] : up[j - 2]) += h;
    (j < 2 ? qm[j] : um[j - 2]) -= h;
    Eigen::VectorXd col = (rates(d, qp, up, {}) - rates(d, qm, um, {})) / (2 * h);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(lin.A[i][j], col(i), 1e-7 * (1 + std::fabs(col(i)))) << i << "," << j;
  }
}

// the four-bar's one degree of freedom: (q1, u1) with q2, q3 on the loop and u2, u3 from it
TEST(Linearize, FourBarOnItsConstraintManifoldAgreesWithFiniteDifferences) {
  Derived d = derive(testing::kFourBar, "four_bar.toml");
  const System& s = d.system;
  std::vector<double> q = s.q_initial, u{0.8};
  Linearization lin = linearize(d.system, d.equations, point(s, q, u));
  ASSERT_EQ(lin.q_names, (std::vector<std::string>{"q1"}));
  ASSERT_EQ(lin.A.size(), 2u);
  auto on_loop = [&](double q1) {
    std::vector<GiNaC::numeric> guess;
    for (double x : q) guess.push_back(x);
    guess[0] = q1;
    std::vector<GiNaC::numeric> p;
    for (double x : s.p_defaults) p.push_back(x);
    std::vector<double> out;
    for (const auto& x : solve_configuration(s, d.equations, guess, 0, p)) out.push_back(x.to_double());
    return out;
  };
  const double h = 1e-6;
  Eigen::VectorXd dq = (rates(d, on_loop(q[0] + h), u, {}) - rates(d, on_loop(q[0] - h), u, {})) / (2 * h);
  Eigen::VectorXd du = (rates(d, q, {u[0] + h}, {}) - rates(d, q, {u[0] - h}, {})) / (2 * h);
  // rows: q1' and u1' (rates() lists q1', q2', q3', u1')
  EXPECT_NEAR(lin.A[0][0], dq(0), 1e-7);
  EXPECT_NEAR(lin.A[0][1], du(0), 1e-7);
  EXPECT_NEAR(lin.A[1][0], dq(3), 1e-6 * (1 + std::fabs(dq(3))));
  EXPECT_NEAR(lin.A[1][1], du(3), 1e-6 * (1 + std::fabs(du(3))));
}

}  // namespace
}  // namespace kanegen::gen
