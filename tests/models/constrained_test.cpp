// Constrained models by integration (generated, compiled and run): a four-bar linkage conserves
// its energy and stays on its loop, and a drift off it decays at the stabilisation rate; a foot held on the ground at its heel and toe by constraints
// moves as the same foot on stiff contact springs, the closer the stiffer the springs.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "generator/constraint_models.h"
#include "kanegen/integrate.h"
#include "support.h"

namespace kanegen {
namespace {

IntegratorOptions tight() {
  IntegratorOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-11;
  return o;
}

TEST(Constrained, FourBarConservesEnergyAndStaysOnItsLoop) {
  testing::JitModel j = testing::jit_model(gen::testing::kFourBar, "four_bar");
  const Model& m = *j.model;
  ASSERT_EQ(m.nq(), 3);
  ASSERT_EQ(m.nu(), 1);
  Data d(m);
  const int energy = m.output_index("energy"), rx = m.output_index("residual_x"), ry = m.output_index("residual_y");
  auto p = m.default_parameters();
  double e0 = 0, drift = 0, residual = 0;
  auto sample = [&](double t, const double* q, const double* u) {
    EXPECT_TRUE(compute_outputs(m, d, t, q, u, nullptr, p.data()));
    if (t == 0) e0 = d.y[energy];
    drift = std::max(drift, std::fabs(d.y[energy] - e0) / std::fabs(e0));
    residual = std::max(residual, std::hypot(d.y[rx], d.y[ry]));
    return true;
  };
  // the crank turns over several times in 3 s
  integrate(m, m.initial_q(), m.initial_u(), p, 0, 3.0, 0.01, tight(), sample);
  std::printf("four-bar over 3 s: relative energy drift %.2e, loop residual at most %.2e m\n", drift, residual);
  EXPECT_LE(drift, 3e-8);
  EXPECT_LE(residual, 1e-9);
}

// drift: started off its loop (q2 moved by 1 mrad), the four-bar's loop residual decays as
// exp(-k t) with the constraints' stabilisation k (10 /s by default); without it (k = 0) it stays
std::vector<double> residual_from_off_the_loop(const std::string& text, const std::string& name) {
  testing::JitModel j = testing::jit_model(text, name);
  const Model& m = *j.model;
  Data d(m);
  const int rx = m.output_index("residual_x"), ry = m.output_index("residual_y");
  auto p = m.default_parameters();
  std::vector<double> q0 = m.initial_q(), out;
  q0[1] += 1e-3;
  integrate(m, q0, m.initial_u(), p, 0, 0.5, 0.25, tight(), [&](double t, const double* q, const double* u) {
    EXPECT_TRUE(compute_outputs(m, d, t, q, u, nullptr, p.data()));
    out.push_back(std::hypot(d.y[rx], d.y[ry]));
    return true;
  });
  return out;
}

TEST(Constrained, FourBarDriftDecaysAtTheStabilisationRate) {
  std::vector<double> r = residual_from_off_the_loop(gen::testing::kFourBar, "four_bar");
  ASSERT_EQ(r.size(), 3u);
  std::printf("four-bar off its loop: residual %.3e, %.3e, %.3e m at 0, 0.25, 0.5 s\n", r[0], r[1], r[2]);
  EXPECT_NEAR(r[1] / r[0], std::exp(-2.5), 1e-6);
  EXPECT_NEAR(r[2] / r[0], std::exp(-5.0), 1e-6);
  std::string unstabilised = gen::testing::kFourBar;
  for (const char* c : {"name = \"closure_x\"\n", "name = \"closure_y\"\n"}) {
    size_t at = unstabilised.find(c);
    unstabilised.insert(at + std::string(c).size(), "stabilisation = 0\n");
  }
  std::vector<double> kept = residual_from_off_the_loop(unstabilised, "four_bar_unstabilised");
  EXPECT_NEAR(kept[2] / kept[0], 1, 1e-6);
}

// a foot (planar: xf, yf, af; its origin the ankle) and a shank on an ankle pin with a torsional
// spring, the shank's mass centre above the ankle; heel at (-0.05, -0.08) and toe at (0.15, -0.08)
// in the foot's frame, on the ground y = 0 with the heel at x = -0.05
std::string foot(const std::string& contact) {
  return R"toml(
gravity = ["0", "-g", "0"]
[[parameter]]
name = "g"
value = 9.81
[[coordinate]]
name = "xf"
[[coordinate]]
name = "yf"
initial = 0.08
[[coordinate]]
name = "af"
[[coordinate]]
name = "b"
initial = 0.2
[[body]]
name = "foot"
mass = "1.0"
mass_centre = ["0.05", "-0.04", "0"]
inertia = { zz = "0.005" }
[[body]]
name = "shank"
mass = "3.0"
mass_centre = ["0", "0.25", "0"]
inertia = { zz = "0.06" }
[[joint]]
name = "ground"
type = "planar"
parent = "N"
child = "foot"
coordinates = ["xf", "yf", "af"]
[[joint]]
name = "ankle"
type = "pin"
parent = "foot"
child = "shank"
axis = "z"
coordinate = "b"
[[torsional_spring]]
name = "ankle_spring"
joint = "ankle"
stiffness = "30"
damping = "0.5"
[[point]]
name = "heel"
body = "foot"
position = ["-0.05", "-0.08", "0"]
[[point]]
name = "toe"
body = "foot"
position = ["0.15", "-0.08", "0"]
)toml" + contact;
}

const std::string kHeldOnTheGround = R"toml(
[[constraint]]
name = "heel_x"
type = "configuration"
expr = "xf - 0.05*cos(af) + 0.08*sin(af) + 0.05"
coordinate = "xf"
[[constraint]]
name = "heel_y"
type = "configuration"
expr = "yf - 0.05*sin(af) - 0.08*cos(af)"
coordinate = "yf"
[[constraint]]
name = "toe_y"
type = "configuration"
expr = "yf + 0.15*sin(af) - 0.08*cos(af)"
coordinate = "af"
)toml";

// the heel on a zero-length spring to its place, the toe on a vertical spring; damping near critical
std::string on_springs(double k) {
  double c = 2 * std::sqrt(k * 4.0);
  return fmt::format(R"toml(
[[parameter]]
name = "k"
value = {}
[[parameter]]
name = "c"
value = {}
[[point]]
name = "heel_place"
frame = "N"
position = ["-0.05", "0", "0"]
[[spring]]
name = "heel_spring"
points = ["heel", "heel_place"]
stiffness = "k"
damping = "c"
[[force]]
name = "toe_spring"
point = "toe"
vector = ["0", "-k*(yf + 0.15*sin(af) - 0.08*cos(af)) - c*(u_yf + 0.15*cos(af)*u_af + 0.08*sin(af)*u_af)", "0"]
)toml", k, c);
}

// the ankle angle b over 1 s, every 10 ms
std::vector<double> ankle_angle(const testing::JitModel& j) {
  const Model& m = *j.model;
  const int b = [&] {
    for (int i = 0; i < m.nq(); ++i)
      if (m.q_names()[i] == "b") return i;
    return -1;
  }();
  std::vector<double> out;
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  integrate(m, m.initial_q(), m.initial_u(), m.default_parameters(), 0, 1.0, 0.01, o,
            [&](double, const double* q, const double*) {
              out.push_back(q[b]);
              return true;
            });
  return out;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
  return worst;
}

TEST(Constrained, FootHeldOnTheGroundMovesAsOnStiffSprings) {
  testing::JitModel held = testing::jit_model(foot(kHeldOnTheGround), "foot_held");
  ASSERT_EQ(held.model->nu(), 1);  // the ankle only
  std::vector<double> reference = ankle_angle(held);
  double soft = largest_difference(ankle_angle(testing::jit_model(foot(on_springs(1e4)), "foot_springs_soft")), reference);
  double stiff = largest_difference(ankle_angle(testing::jit_model(foot(on_springs(1e6)), "foot_springs_stiff")), reference);
  std::printf("foot: ankle angle within %.2e rad of the constrained foot's on springs of 1e4 N/m, %.2e on 1e6 N/m\n",
              soft, stiff);
  EXPECT_LT(stiff, 2e-3);
  EXPECT_LT(stiff, soft / 10);  // the springs' compliance is the difference: 100 times stiffer, far closer
  // the ankle swings: the comparison is of motion, not of rest
  EXPECT_GT(*std::max_element(reference.begin(), reference.end()) - *std::min_element(reference.begin(), reference.end()), 0.1);
}

}  // namespace
}  // namespace kanegen
