// Outputs of chosen bodies and about chosen points against hand-derived values (evaluated
// symbolically, no codegen), and output keys that do not apply being errors.
#include <gtest/gtest.h>

#include <cmath>

#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"
#include "two_links.h"

namespace kanegen::gen {
namespace {

// the two-link chain of two_links.h with a point `tip` at A's joint to B and gravity along -y
const std::string kChain = "gravity = [\"0\", \"-9.81\", \"0\"]\n" + testing::two_links(R"([[point]]
name = "tip"
body = "A"
position = ["1", "0", "0"]
)");

GeneratedModel make(const std::string& text) {
  return generate_model_from_spec(load_model_spec_from_string(text, "t.toml"), "t.toml");
}

std::string error_of(const std::string& text) {
  try {
    make(text);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// the state used below and the mass centres' positions and velocities it gives, by hand
struct ChainState {
  double q1 = 0.3, q2 = -0.8, u1 = 1.1, u2 = 0.4;
  double a = q1, b = q1 + q2, wa = u1, wb = u1 + u2;
  double cax = 0.5 * std::cos(a), cay = 0.5 * std::sin(a);
  double vax = -0.5 * std::sin(a) * wa, vay = 0.5 * std::cos(a) * wa;
  double tx = std::cos(a), ty = std::sin(a), vtx = -std::sin(a) * wa, vty = std::cos(a) * wa;
  double cbx = tx + 0.4 * std::cos(b), cby = ty + 0.4 * std::sin(b);
  double vbx = vtx - 0.4 * std::sin(b) * wb, vby = vty + 0.4 * std::cos(b) * wb;
};

std::vector<double> outputs(const GeneratedModel& g, const ChainState& s) {
  return testing::evaluate(g.system, g.equations, 0, {s.q1, s.q2}, {s.u1, s.u2}, {0, 0}, {}, {40.0, 0.7, 25.0}).y;
}

TEST(Outputs, MassCentreOfOneBodyAndOfASubtree) {
  auto g = make(kChain + R"(
[[output]]
name = "cb"
quantity = "mass_centre_position"
body = "B"
components = ["x", "y"]
[[output]]
name = "ca"
quantity = "mass_centre_position"
subtree = "A"
components = ["x", "y"]
[[output]]
name = "vb"
quantity = "mass_centre_velocity"
bodies = ["B"]
components = ["x", "y"]
[[output]]
name = "pb"
quantity = "linear_momentum"
subtree = "B"
components = ["x", "y"]
)");
  ChainState s;
  auto y = outputs(g, s);
  ASSERT_EQ(y.size(), 8u);
  EXPECT_NEAR(y[0], s.cbx, 1e-14);
  EXPECT_NEAR(y[1], s.cby, 1e-14);
  // the subtree of A is the whole chain
  EXPECT_NEAR(y[2], (1.0 * s.cax + 1.3 * s.cbx) / 2.3, 1e-14);
  EXPECT_NEAR(y[3], (1.0 * s.cay + 1.3 * s.cby) / 2.3, 1e-14);
  EXPECT_NEAR(y[4], s.vbx, 1e-14);
  EXPECT_NEAR(y[5], s.vby, 1e-14);
  EXPECT_NEAR(y[6], 1.3 * s.vbx, 1e-14);
  EXPECT_NEAR(y[7], 1.3 * s.vby, 1e-14);
}

TEST(Outputs, AngularMomentumAboutAPointAndOfOneBody) {
  auto g = make(kChain + R"(
[[output]]
name = "h_origin"
quantity = "angular_momentum"
point = "N"
components = ["z"]
[[output]]
name = "h_b_tip"
quantity = "angular_momentum"
body = "B"
point = "tip"
components = ["z"]
[[output]]
name = "h_b"
quantity = "angular_momentum"
body = "B"
components = ["z"]
[[output]]
name = "ke_b"
quantity = "kinetic_energy"
body = "B"
)");
  ChainState s;
  auto y = outputs(g, s);
  ASSERT_EQ(y.size(), 4u);
  auto cross_z = [](double rx, double ry, double vx, double vy) { return rx * vy - ry * vx; };
  double h_origin = 1.0 * cross_z(s.cax, s.cay, s.vax, s.vay) + 0.1 * s.wa +
                    1.3 * cross_z(s.cbx, s.cby, s.vbx, s.vby) + 0.08 * s.wb;
  EXPECT_NEAR(y[0], h_origin, 1e-13);
  // about the moving tip: m (r_B - r_tip) x v_B (absolute velocity, as SymPy's angular_momentum)
  EXPECT_NEAR(y[1], 1.3 * cross_z(s.cbx - s.tx, s.cby - s.ty, s.vbx, s.vby) + 0.08 * s.wb, 1e-13);
  // about its own mass centre: I w
  EXPECT_NEAR(y[2], 0.08 * s.wb, 1e-13);
  EXPECT_NEAR(y[3], 0.5 * 1.3 * (s.vbx * s.vbx + s.vby * s.vby) + 0.5 * 0.08 * s.wb * s.wb, 1e-13);
}

TEST(Outputs, KeysThatDoNotApplyAreErrors) {
  auto with = [](const std::string& output) { return kChain + "\n[[output]]\nname = \"o\"\n" + output; };
  EXPECT_NE(error_of(with("quantity = \"position\"\npoint = \"tip\"\nbody = \"A\"\n"))
                .find("output 'o': 'body' does not apply to quantity 'position'"),
            std::string::npos);
  EXPECT_NE(error_of(with("quantity = \"mass_centre_position\"\npoint = \"tip\"\n"))
                .find("'point' does not apply to quantity 'mass_centre_position'"),
            std::string::npos);
  EXPECT_NE(error_of(with("quantity = \"kinetic_energy\"\nframe = \"A\"\n"))
                .find("'frame' does not apply to quantity 'kinetic_energy'"),
            std::string::npos);
  EXPECT_NE(error_of(with("expr = \"q1\"\nbody = \"A\"\n")).find("'body' does not apply to an expression"),
            std::string::npos);
  EXPECT_NE(error_of(with("quantity = \"linear_momentum\"\nbody = \"A\"\nsubtree = \"A\"\n"))
                .find("give at most one of 'body', 'bodies' and 'subtree'"),
            std::string::npos);
  EXPECT_NE(error_of(with("quantity = \"mass_centre_position\"\nbodies = [\"A\", \"C\"]\n")).find("unknown body 'C'"),
            std::string::npos);
  std::string e = error_of(with("quantity = \"centre_of_mass\"\n"));
  EXPECT_EQ(e.rfind("t.toml:", 0), 0u) << e;
  EXPECT_NE(e.find("unknown quantity 'centre_of_mass' ("), std::string::npos) << e;
}

}  // namespace
}  // namespace kanegen::gen
