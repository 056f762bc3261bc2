// Autolev import as a whole: the PyDy examples Debian ships against closed forms and a second
// formulation, TD_v2's two-point kinematics, and how an import that stops reports itself.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "kanegen/gen/autolev.h"
#include "kanegen/gen/pipeline.h"
#include "located_error.h"
#include "numeric_eval.h"

namespace kanegen::gen {
namespace {

namespace fs = std::filesystem;
const std::string kPydy = "/usr/lib/python3/dist-packages/sympy/parsing/autolev/test-examples/pydy-example-repo/";

GeneratedModel imported(const std::string& path, std::vector<std::string>* warnings = nullptr) {
  AutolevImport im = import_autolev(path);
  if (warnings) *warnings = im.warnings;
  return generate_model_from_spec(imported_model_spec(im), path);
}
GeneratedModel native(const std::string& text) {
  return generate_model_from_spec(load_model_spec_from_string(text, "t.toml"), "t.toml");
}
#define NEED(path) \
  if (!fs::exists(path)) GTEST_SKIP() << path << " is missing (Debian package python3-sympy)"

testing::NumericEquations at(const GeneratedModel& g, const std::vector<double>& q, const std::vector<double>& u,
                             double t = 0.3) {
  std::vector<double> zero(g.system.u.size(), 0.0), r(g.system.r.size(), 0.0);
  return testing::evaluate(g.system, g.equations, t, q, u, zero, r, g.system.p_defaults);
}

TEST(AutolevImport, DoublePendulumMatchesClosedForm) {
  NEED(kPydy + "double_pendulum.al");
  std::vector<std::string> w;
  auto g = imported(kPydy + "double_pendulum.al", &w);
  EXPECT_TRUE(w.empty());
  ASSERT_EQ(g.system.q_names, (std::vector<std::string>{"Q1", "Q2"}));
  ASSERT_EQ(g.system.u_names, (std::vector<std::string>{"U1", "U2"}));
  const double m = 1, L = 1, G = 9.81;  // the listing's INPUT values
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int k = 0; k < 5; ++k) {
    double q1 = d(rng), q2 = d(rng), u1 = d(rng), u2 = d(rng);
    auto e = at(g, {q1, q2}, {u1, u2});
    // absolute angles from n1, gravity along +n1 (Lagrange)
    double c = std::cos(q1 - q2), s = std::sin(q1 - q2);
    EXPECT_NEAR(e.M[0], 2 * m * L * L, 1e-12);
    EXPECT_NEAR(e.M[1], m * L * L * c, 1e-12);
    EXPECT_NEAR(e.M[3], m * L * L, 1e-12);
    EXPECT_NEAR(e.F[0], -m * L * L * s * u2 * u2 - 2 * m * G * L * std::sin(q1), 1e-10);
    EXPECT_NEAR(e.F[1], m * L * L * s * u1 * u1 - m * G * L * std::sin(q2), 1e-10);
  }
}

TEST(AutolevImport, MassSpringDamperMatchesClosedForm) {
  NEED(kPydy + "mass_spring_damper.al");
  std::vector<std::string> w;
  auto g = imported(kPydy + "mass_spring_damper.al", &w);
  // VARIABLES O is never assigned (INPUT O = 2): a parameter, with a warning
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find(":3:11: variable 'O' is never assigned"), std::string::npos) << w[0];
  const double M = 1, K = 1, B = 0.2, G = 9.8, O = 2, x = 0.37, v = -0.8, t = 0.9;
  auto e = at(g, {x}, {v}, t);
  EXPECT_NEAR(e.M[0], M, 1e-14);
  EXPECT_NEAR(e.F[0], M * G - K * x - B * v + O * std::sin(t), 1e-12);
}

TEST(AutolevImport, ChaosPendulumMatchesANativeModel) {
  NEED(kPydy + "chaos_pendulum.al");
  std::vector<std::string> w;
  auto g = imported(kPydy + "chaos_pendulum.al", &w);
  EXPECT_TRUE(w.empty());
  // the same system written with pin joints: a second formulation
  auto n = native(R"(gravity = ["0", "0", "G"]
[[parameter]]
name = "LB"
value = 0.2
[[parameter]]
name = "H"
value = 0.1
[[parameter]]
name = "W"
value = 0.2
[[parameter]]
name = "MA"
value = 0.01
[[parameter]]
name = "MB"
value = 0.1
[[parameter]]
name = "G"
value = 9.81
[[coordinate]]
name = "THETA"
speed = "OMEGA"
[[coordinate]]
name = "PHI"
speed = "ALPHA"
[[body]]
name = "A"
mass = "MA"
mass_centre = ["0", "0", "(LB-H/2)/2"]
inertia = { xx = "MA*(LB-H/2)^2/12", yy = "MA*(LB-H/2)^2/12" }
[[body]]
name = "B"
mass = "MB"
inertia = { xx = "MB*H^2/12", yy = "MB*(W^2+H^2)/12", zz = "MB*W^2/12" }
[[joint]]
name = "a"
type = "pin"
parent = "N"
child = "A"
axis = "y"
coordinate = "THETA"
[[joint]]
name = "b"
type = "pin"
parent = "A"
child = "B"
location = ["0", "0", "LB"]
axis = "z"
coordinate = "PHI"
)");
  ASSERT_EQ(g.system.q_names, n.system.q_names);
  ASSERT_EQ(g.system.u_names, n.system.u_names);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-2, 2);
  for (int k = 0; k < 5; ++k) {
    std::vector<double> q{d(rng), d(rng)}, u{d(rng), d(rng)};
    auto a = at(g, q, u), b = at(n, q, u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.M[i], b.M[i], 1e-14);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(a.F[i], b.F[i], 1e-12);
  }
}

// PyDy's non-minimal pendulum: a particle at (Q1, Q2) held at the distance L from PN by DEPENDENT
// (its velocity along the rod is zero) with Q1's speed dependent; one degree of freedom. The listing
// writes V_P_N> = DT(P_P_PN>, N), the derivative of the position of PN from P: minus the
// particle's velocity, which the import keeps as written (a warning). Its partial velocity is
// then minus the true one, so gravity G n1 does work as -G n1 would: a pendulum hanging along -n1.
// With theta = atan(Q2/Q1): theta'' = (G/L) sin(theta), Q2 = L sin(theta).
TEST(AutolevImport, NonMinPendulumImportsItsConstraintAndMatchesClosedForm) {
  NEED(kPydy + "non_min_pendulum.al");
  auto g = imported(kPydy + "non_min_pendulum.al");
  ASSERT_EQ(g.system.u_names, (std::vector<std::string>{"u_Q2"}));
  ASSERT_EQ(g.system.u_dependent_names, (std::vector<std::string>{"u_Q1"}));
  const double L = 1.3, M = 2.0, G = 9.81;
  std::vector<double> p(g.system.p_names.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = g.system.p_names[i] == "L" ? L : g.system.p_names[i] == "M" ? M : G;
  for (double theta : {0.3, -1.1, 2.0})
    for (double rate : {0.0, 1.7}) {
      double q1 = L * std::cos(theta), q2 = L * std::sin(theta), u2 = L * std::cos(theta) * rate;
      auto e = testing::evaluate(g.system, g.equations, 0, {q1, q2}, {u2}, {0}, {}, p);
      double q2dd = L * std::cos(theta) * (G / L) * std::sin(theta) - L * std::sin(theta) * rate * rate;
      EXPECT_NEAR(e.F[0] / e.M[0], q2dd, 1e-10) << theta << " " << rate;
      EXPECT_NEAR(e.G[0], -q2 * rate, 1e-12);  // Q1' = -L sin(theta) theta', from the constraint
    }
}

TEST(AutolevImport, AnErrorCarriesTheWarningsBeforeIt) {
  const char* listing = "newtonian n\nbodies a\nconstants m\nmotionvariables' q', u'\nq' = u\n"
                        "frobnicate(x)\nmass a = m\nsimprot(n, b, 3, q)\n";
  try {
    import_autolev_from_string(listing, "e.al", AutolevOptions{true});
    FAIL() << "no error";
  } catch (const AutolevError& e) {
    EXPECT_EQ(e.where().str(), "e.al:8:12");
    ASSERT_EQ(e.warnings().size(), 1u);
    EXPECT_NE(e.warnings()[0].find("e.al:6:1: 'frobnicate'"), std::string::npos) << e.warnings()[0];
    // what() prints both, the warnings first
    std::string all = e.what();
    EXPECT_LT(all.find("warning: e.al:6:1:"), all.find("e.al:8:12: 'b' is not a frame or body"));
  }
}

TEST(AutolevImport, AnInvalidImportedModelIsReportedInTheListing) {
  // coordinates that move nothing import, but the model validator refuses them: the error is at
  // the coordinate's declaration in the listing, not in a file the user does not have
  AutolevImport im = import_autolev_from_string(
      "newtonian n\nvariables q{2}'\nmotionvariables' u{2}'\nq1' = u1 + u2\nq2' = u1\n", "bad.al");
  testing::expect_located_error([&] { imported_model_spec(im); }, "bad.al:2:11",
                                "the imported model is not valid: coordinate 'q1' is not used");
}

TEST(AutolevImport, GravityWithoutItsClosingParenthesis) {
  testing::expect_located_error([] { import_autolev_from_string("newtonian n\nconstants g\nGravity(-g*n2>\n", "g.al"); },
                                "g.al:3:15", "expected ')' after the gravity vector, found the end of the statement");
}

// the thesis listing: V2PTS over varying distances found and kept; the import is a valid model
TEST(AutolevImport, ThesisListingTwoPointKinematics) {
  const std::string path = std::string(KANEGEN_SOURCE_DIR) + "/../shared/thesis/TD_v2.al";
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/thesis/TD_v2.al is not here (a user's clone has no ../shared)";
  std::vector<std::string> w;
  auto g = imported(path, &w);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find(":571:1: v2pts(n, j, p18, p21): the distance from 'p18' to 'p21' depends on q26"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find(":573:1: v2pts(n, ijw, p43, p44): the distance from 'p43' to 'p44' depends on q19"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find(":574:1: v2pts(n, ijw, p43, ijwo): the distance from 'p43' to 'ijwo' depends on q19"), std::string::npos) << w[2];
  ASSERT_EQ(g.system.q.size(), 27u);
  for (int i = 0; i < 27; ++i) EXPECT_EQ(g.system.q_names[i], "q" + std::to_string(i + 1));
  // the mass matrix is symmetric positive definite at a random state (Cholesky succeeds)
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-0.3, 0.3);
  std::vector<double> q(27), u(27);
  for (auto& x : q) x = d(rng);
  for (auto& x : u) x = d(rng);
  auto e = at(g, q, u);
  const int n = 27;
  std::vector<double> L(n * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      EXPECT_NEAR(e.M[i * n + j], e.M[j * n + i], 1e-12 * (1 + std::abs(e.M[i * n + j])));
      double s = e.M[i * n + j];
      for (int k = 0; k < j; ++k) s -= L[i * n + k] * L[j * n + k];
      if (i == j) {
        ASSERT_GT(s, 0.0) << "not positive definite at row " << i;
        L[i * n + i] = std::sqrt(s);
      } else {
        L[i * n + j] = s / L[j * n + j];
      }
    }
}

}  // namespace
}  // namespace kanegen::gen
