// Joint types and loads against hand-derived generalised forces (evaluated symbolically, no codegen).
#include <gtest/gtest.h>

#include <cmath>

#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"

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
  auto g = make(R"([[parameter]]
name = "T"
value = 3.0
[[coordinate]]
name = "q1"
[[coordinate]]
name = "q2"
[[body]]
name = "A"
mass = "1"
mass_centre = ["0.5", "0", "0"]
inertia = { zz = "0.1" }
[[body]]
name = "B"
mass = "1"
mass_centre = ["0.5", "0", "0"]
inertia = { zz = "0.1" }
[[joint]]
name = "j1"
type = "pin"
parent = "N"
child = "A"
coordinate = "q1"
[[joint]]
name = "j2"
type = "pin"
parent = "A"
child = "B"
location = ["1", "0", "0"]
coordinate = "q2"
[[torque]]
name = "muscle"
body = "B"
reaction = "A"
frame = "A"
vector = ["0", "0", "T"]
)");
  auto n = testing::evaluate(g.system, g.equations, 0, {0.2, 0.9}, {0, 0}, {0, 0}, {}, {3.0});
  EXPECT_NEAR(n.F[0], 0.0, 1e-15);
  EXPECT_NEAR(n.F[1], 3.0, 1e-15);
}

}  // namespace
}  // namespace kanegen::gen
