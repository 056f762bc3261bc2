// Joint types and loads against hand-derived generalised forces (evaluated symbolically, no codegen).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"
#include "two_links.h"

namespace kanegen::gen {
namespace {

GeneratedModel make(const std::string& text) {
  return generate_model_from_spec(load_model_spec_from_string(text, "t.toml"), "t.toml");
}

TEST(Joints, WeldAddsARigidlyAttachedBody) {
  // pendulum A (point mass m1 at -l1) with B welded at A's tip, rotated by 0.4 rad, B's mass
  // centre 0.3 along B's x, inertia Izz: one rigid body about the pivot
  auto g = make(R"(gravity = ["0", "-g", "0"]
[[parameter]]
name = "m1"
value = 1.5
[[parameter]]
name = "m2"
value = 0.7
[[parameter]]
name = "l1"
value = 1.2
[[parameter]]
name = "Izz"
value = 0.05
[[parameter]]
name = "g"
value = 9.81
[[coordinate]]
name = "q1"
[[body]]
name = "A"
mass = "m1"
mass_centre = ["0", "-l1", "0"]
[[body]]
name = "B"
mass = "m2"
mass_centre = ["0.3", "0", "0"]
inertia = { zz = "Izz" }
[[joint]]
name = "pivot"
type = "pin"
parent = "N"
child = "A"
coordinate = "q1"
[[joint]]
name = "glue"
type = "weld"
parent = "A"
child = "B"
location = ["0", "-l1", "0"]
rotations = [["z", "0.4"]]
)");
  const double m1 = 1.5, m2 = 0.7, l1 = 1.2, Izz = 0.05, gr = 9.81, q = 0.8;
  auto n = testing::evaluate(g.system, g.equations, 0, {q}, {0.3}, {0}, {}, {m1, m2, l1, Izz, gr});
  // B's mass centre in A's frame: (0, -l1) + 0.3 (cos 0.4, sin 0.4)
  const double bx = 0.3 * std::cos(0.4), by = -l1 + 0.3 * std::sin(0.4);
  EXPECT_NEAR(n.M[0], m1 * l1 * l1 + m2 * (bx * bx + by * by) + Izz, 1e-13);
  // gravity torque: -(m1 g l1 sin q) + m2 g (moment arm of B about the pivot)
  const double xb = std::cos(q) * bx - std::sin(q) * by;  // N-x of B's mass centre
  EXPECT_NEAR(n.F[0], -m1 * gr * l1 * std::sin(q) - m2 * gr * xb, 1e-12);
}

TEST(Loads, SpringWithRestLengthAndInputForceInARotatedFrame) {
  auto g = make(R"([[parameter]]
name = "m"
value = 2.0
[[parameter]]
name = "k"
value = 30.0
[[parameter]]
name = "c"
value = 0.7
[[parameter]]
name = "L0"
value = 0.5
[[coordinate]]
name = "x"
speed = "v"
[[input]]
name = "P"
[[frame]]
name = "tilted"
parent = "N"
rotations = [["z", "0.3"]]
[[body]]
name = "block"
mass = "m"
[[point]]
name = "anchor"
body = "N"
position = ["0", "0", "0"]
[[joint]]
name = "rail"
type = "slider"
parent = "N"
child = "block"
axis = "x"
coordinate = "x"
[[spring]]
name = "s"
points = ["block", "anchor"]
stiffness = "k"
damping = "c"
rest_length = "L0"
[[force]]
name = "push"
point = "block"
frame = "tilted"
vector = ["P", "0", "0"]
)");
  const double m = 2, k = 30, c = 0.7, L0 = 0.5, x = 1.3, v = -0.4, P = 5;
  auto n = testing::evaluate(g.system, g.equations, 0, {x}, {v}, {0}, {P}, {m, k, c, L0});
  EXPECT_NEAR(n.M[0], m, 1e-15);
  // spring along x (x > 0): -(k (x - L0) + c v); the push's x component: P cos 0.3
  EXPECT_NEAR(n.F[0], -(k * (x - L0) + c * v) + P * std::cos(0.3), 1e-12);
}

TEST(Loads, TorqueWithReactionActsOnTheRelativeAngleOnly) {
  auto g = make(testing::two_links(R"([[torque]]
name = "muscle"
body = "B"
reaction = "A"
frame = "A"
vector = ["0", "0", "3"]
)"));
  auto n = testing::evaluate(g.system, g.equations, 0, {0.2, 0.9}, {0, 0}, {0, 0}, {}, {40.0, 0.7, 25.0});
  EXPECT_NEAR(n.F[0], 0.0, 1e-15);
  EXPECT_NEAR(n.F[1], 3.0, 1e-15);
}

TEST(Loads, TorsionalSpringIsTheTorquePairWrittenByHand) {
  auto spring = make(testing::two_links(R"([[torsional_spring]]
name = "s"
joint = "j2"
stiffness = "k"
damping = "c"
rest_angle = "0.25"
)"));
  auto by_hand = make(testing::two_links(R"([[torque]]
name = "s"
body = "B"
reaction = "A"
frame = "A"
vector = ["0", "0", "-k*(q2 - 0.25) - c*u2"]
)"));
  std::vector<double> p = {40.0, 0.7, 25.0};
  for (auto [q1, q2, u1, u2] : {std::array<double, 4>{0.2, 0.9, -1.3, 2.1}, {-1.0, -0.4, 0.5, -0.7}}) {
    auto a = testing::evaluate(spring.system, spring.equations, 0, {q1, q2}, {u1, u2}, {0, 0}, {}, p);
    auto b = testing::evaluate(by_hand.system, by_hand.equations, 0, {q1, q2}, {u1, u2}, {0, 0}, {}, p);
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(a.F[i], b.F[i], 1e-13);
  }
  auto n = testing::evaluate(spring.system, spring.equations, 0, {0.2, 0.9}, {0, 0}, {0, 0}, {}, p);
  EXPECT_NEAR(n.F[1], -40.0 * (0.9 - 0.25), 1e-13);
}

// the energy E = T + V_gravity + V_elastic of an undamped chain is conserved: dE/dt = dE/dq q' +
// dE/du u' = 0 with u' = M^-1 F, dE/dq and dE/du by central differences of the output
void expect_energy_conserved(const GeneratedModel& g, const std::vector<double>& p) {
  std::vector<double> q = {0.4, -0.7}, u = {1.2, -0.5};
  auto at = [&](std::vector<double> qq, std::vector<double> uu) {
    return testing::evaluate(g.system, g.equations, 0, qq, uu, {0, 0}, {}, p);
  };
  auto n = at(q, u);
  double det = n.M[0] * n.M[3] - n.M[1] * n.M[2];
  double ud[2] = {(n.M[3] * n.F[0] - n.M[1] * n.F[1]) / det, (n.M[0] * n.F[1] - n.M[2] * n.F[0]) / det};
  double dEdt = 0, scale = 0, h = 1e-6;
  for (int i = 0; i < 2; ++i) {
    auto qp = q, qm = q, up = u, um = u;
    qp[i] += h, qm[i] -= h, up[i] += h, um[i] -= h;
    double dq = (at(qp, u).y.back() - at(qm, u).y.back()) / (2 * h);
    double du = (at(q, up).y.back() - at(q, um).y.back()) / (2 * h);
    dEdt += dq * n.G[i] + du * ud[i];
    scale += std::abs(dq * n.G[i]) + std::abs(du * ud[i]);
  }
  EXPECT_LT(std::abs(dEdt), 1e-7 * scale) << dEdt;
}

TEST(Loads, TorsionalSpringsEnergyIsConserved) {
  const std::string energy = R"([[output]]
name = "energy"
expr = "kinetic_energy + gravity_energy + elastic_energy"
)";
  const std::string linear = R"([[torsional_spring]]
name = "s"
joint = "j2"
stiffness = "k"
rest_angle = "0.25"
)";
  // a cubic spring: its energy integrated by the generator
  const std::string cubic = R"([[torsional_spring]]
name = "s"
joint = "j2"
elastic_torque = "-k*deflection - k3*deflection^3"
)";
  // no closed form: the energy given, and checked
  const std::string sine = R"x([[torsional_spring]]
name = "s"
joint = "j2"
elastic_torque = "-k*sin(deflection)"
energy = "k*(1 - cos(deflection))"
)x";
  std::string gravity = "gravity = [\"0\", \"-9.81\", \"0\"]\n";
  std::vector<double> p = {40.0, 0.7, 25.0};
  for (const auto& s : {linear, cubic, sine}) expect_energy_conserved(make(gravity + testing::two_links(s + energy)), p);
  // the cubic spring's energy in closed form: k d^2/2 + k3 d^4/4
  auto g = make(testing::two_links(cubic + "[[output]]\nname = \"elastic_energy\"\nquantity = \"elastic_energy\"\n"));
  auto n = testing::evaluate(g.system, g.equations, 0, {0.1, 0.6}, {0, 0}, {0, 0}, {}, p);
  EXPECT_NEAR(n.y[0], 40.0 * 0.36 / 2 + 25.0 * std::pow(0.6, 4) / 4, 1e-13);
}

TEST(Loads, TorsionalSpringErrors) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      make(text);
    } catch (const ModelError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(testing::two_links("[[torsional_spring]]\nname = \"s\"\njoint = \"j2\"\nelastic_torque = \"-k*sin(deflection)\"\n"))
                .find("give 'energy' (of deflection)"),
            std::string::npos);
  EXPECT_NE(error_of(testing::two_links("[[torsional_spring]]\nname = \"s\"\njoint = \"j2\"\nelastic_torque = \"-k*deflection\"\n"
                               "energy = \"k*deflection^2\"\n"))
                .find("'energy' is not the potential of 'elastic_torque'"),
            std::string::npos);
  EXPECT_NE(error_of(testing::two_links("[[torsional_spring]]\nname = \"s\"\njoint = \"jx\"\nstiffness = \"k\"\n"))
                .find("'jx' is not a pin or compliant joint"),
            std::string::npos);
  EXPECT_NE(error_of(testing::two_links("[[torsional_spring]]\nname = \"s\"\njoint = \"j2\"\nstiffness = \"k\"\nelastic_torque = \"k\"\n"))
                .find("give exactly one of 'stiffness' and 'elastic_torque'"),
            std::string::npos);
  EXPECT_NE(error_of(testing::two_links("[[torsional_spring]]\nname = \"s\"\njoint = \"j2\"\nstiffness = \"k*q1\"\n"))
                .find("may not depend on coordinate 'q1'"),
            std::string::npos);
}

}  // namespace
}  // namespace kanegen::gen
