// SimulationRhs::jacobian against central differences of SimulationRhs::evaluate: in contact (both
// forces acting), at the smoothed clamp's ramp, with the SEC states, on the thesis models and the
// hopper; and the simulation with it against the one with difference quotients.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hopper.h"
#include "kanegen/biomech/contact.h"
#include "support/central_differences.h"
#include "thesis_scenario.h"

namespace kanegen::simulate {
namespace {

using testing::lifted;
using testing::state_vector;

constexpr double kTolerance = 1e-6;

// the Jacobian's blocks (rows q, u, theta_cc, impulse x columns q, u, theta_cc) against central
// differences; the impulse columns are zero
void expect_jacobian_matches(SimulationRhs& rhs, const Model& m, double t, const std::vector<double>& y,
                             const std::string& what) {
  ASSERT_TRUE(rhs.has_jacobian()) << what;
  const int n = rhs.size(), nq = m.nq(), nu = m.nu(), nsec = rhs.n_sec();
  Eigen::MatrixXd J(n, n);
  ASSERT_EQ(rhs.jacobian(t, y.data(), J.data()), 0) << what;
  auto f = [&](const std::vector<double>& x) {
    Eigen::VectorXd yd(n);
    EXPECT_EQ(rhs.evaluate(t, x.data(), yd.data()), 0);
    return yd;
  };
  const int starts[] = {0, nq, nq + nu, nq + nu + nsec, n};
  const char* names[] = {"q", "u", "theta_cc", "impulse"};
  for (int cb = 0; cb < 3; ++cb) {
    if (starts[cb + 1] == starts[cb]) continue;
    // differences by this block's states only
    auto block = [&](const std::vector<double>& xs) {
      std::vector<double> x = y;
      std::copy(xs.begin(), xs.end(), x.begin() + starts[cb]);
      return f(x);
    };
    const kanegen::testing::Differences d =
        kanegen::testing::central_differences(block, std::vector<double>(y.begin() + starts[cb], y.begin() + starts[cb + 1]));
    for (int rb = 0; rb < 4; ++rb) {
      const int r0 = starts[rb], nr = starts[rb + 1] - starts[rb], c0 = starts[cb], nc = starts[cb + 1] - starts[cb];
      if (nr == 0) continue;
      kanegen::testing::Differences part{d.d.block(r0, 0, nr, nc), d.floor};
      Eigen::Index wi = 0, wj = 0;
      (J.block(r0, c0, nr, nc) - part.d).cwiseAbs().maxCoeff(&wi, &wj);
      EXPECT_LE(kanegen::testing::relative_difference(J.block(r0, c0, nr, nc), part), kTolerance)
          << what << ": d " << names[rb] << "' / d " << names[cb] << ", worst at (" << r0 + wi << ", " << c0 + wj
          << "): " << J(r0 + wi, c0 + wj) << " against " << part.d(wi, wj);
    }
  }
  EXPECT_EQ(J.rightCols(2).cwiseAbs().maxCoeff(), 0.0) << what << ": the impulse enters nothing";
}

// the joints' rates moved off their initial values (at rest a joint's rate sits on the
// torque-velocity curve's kink at 0, where one-sided and central differences differ); the body
// still falls, so that no element's vertical force is near the clamp's kink
ModelState moving(const Simulation& sim, ModelState st) {
  for (std::size_t j = 0; j < sim.joints.size(); ++j)
    st.u[sim.joints[j].u] += 0.3 * std::sin(1.0 + 2.0 * static_cast<double>(j));
  return st;
}

// the thesis scenario pressed `depth` into the ground, moving, every element anchored 2 mm behind
// where it is
std::vector<double> pressed(testing::Scenario& s, SimulationRhs& rhs, double depth, double t) {
  std::vector<double> y = state_vector(rhs, s.model, moving(s.sim, lifted(s.sim, -depth)), t);
  std::vector<biomech::PointState> ps(s.sim.contacts.size());
  rhs.points(t, y.data(), ps);
  for (std::size_t i = 0; i < ps.size(); ++i) rhs.anchors()[i] = {true, ps[i].y - 0.002};
  return y;
}

// both forces of some element act at the state, and no element is within 0.1 mm of the ground
// (where the force law has its kink)
void expect_contact_active(SimulationRhs& rhs, const Simulation& sim, double t, const std::vector<double>& y) {
  std::vector<double> yd(rhs.size());
  ASSERT_EQ(rhs.evaluate(t, y.data(), yd.data()), 0);
  std::vector<biomech::PointState> ps(sim.contacts.size());
  rhs.points(t, y.data(), ps);
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_GT(std::fabs(ps[i].z), 1e-4) << sim.contacts[i].name;
  int both = 0;
  for (const ContactElement& c : sim.contacts)
    both += rhs.inputs()[c.force_vertical] != 0 && rhs.inputs()[c.force_horizontal] != 0;
  EXPECT_GT(both, 0);
}

// a thesis scenario pressed `depth` into the ground at t
void expect_pressed_jacobian_matches(testing::Scenario& s, double depth, double t, const std::string& what) {
  SimulationRhs rhs(s.sim);
  const std::vector<double> y = pressed(s, rhs, depth, t);
  expect_contact_active(rhs, s.sim, t, y);
  expect_jacobian_matches(rhs, s.model, t, y, what);
}

TEST(SimulationJacobian, CompliantInContactMatchesDifferences) {
  expect_pressed_jacobian_matches(*testing::compliant(), 0.004, 0.01, "compliant, direct");
}

TEST(SimulationJacobian, CompliantWithSecStatesMatchesDifferences) {
  auto s = testing::compliant({"actuators.formulation=sec"});
  SimulationRhs rhs(s->sim);
  ASSERT_GT(rhs.n_sec(), 0);
  std::vector<double> y = pressed(*s, rhs, 0.004, 0.05);
  // theta_cc off its equilibrium, so that the contractile components move
  for (int i = 0; i < rhs.n_sec(); ++i) y[s->model.nq() + s->model.nu() + i] += 0.01 * (i % 3 - 1);
  expect_contact_active(rhs, s->sim, 0.05, y);
  expect_jacobian_matches(rhs, s->model, 0.05, y, "compliant, SEC");
}

TEST(SimulationJacobian, PinMatchesDifferences) {
  expect_pressed_jacobian_matches(*testing::pin(), 0.004, 0.02, "pin, direct");
}

TEST(SimulationJacobian, OnTheClampsRampMatchesDifferences) {
  // the C1 ramp R^2 / 2w: with w = 1e6 N every vertical force in contact is on it
  auto s = testing::compliant({"ground.clamp_smoothing_N=1e6"});
  SimulationRhs rhs(s->sim);
  const std::vector<double> y = pressed(*s, rhs, 0.004, 0.01);
  std::vector<biomech::PointState> ps(s->sim.contacts.size());
  rhs.points(0.01, y.data(), ps);
  int on_ramp = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double rz = biomech::vertical_force_unclamped(s->sim.contacts[i].vertical, s->sim.ground.options, ps[i]);
    on_ramp += ps[i].z < 0 && rz > 0 && rz < 1e6;
  }
  EXPECT_GT(on_ramp, 0);
  expect_jacobian_matches(rhs, s->model, 0.01, y, "compliant, clamp ramp");
}

TEST(SimulationJacobian, HopperMatchesDifferences) {
  Model m(kanegen_model_hopper());
  ScenarioFile file = ScenarioFile::load(std::string(KANEGEN_HOPPER_EXAMPLES) + "/landing.toml");
  const Simulation sim = resolve_simulation(file, m);
  SimulationRhs rhs(sim);
  ModelState st = moving(sim, initial_state(sim));
  st.q[sim.initial.vertical_coordinate] -= 0.015;
  std::vector<double> y = state_vector(rhs, m, st, 0.02);
  std::vector<biomech::PointState> ps(sim.contacts.size());
  rhs.points(0.02, y.data(), ps);
  for (std::size_t i = 0; i < ps.size(); ++i) rhs.anchors()[i] = {true, ps[i].y - 0.002};
  expect_contact_active(rhs, sim, 0.02, y);
  expect_jacobian_matches(rhs, m, 0.02, y, "hopper");
}

// the same drop jump with both Jacobians: the Newton iterations differ, so the trajectories differ
// by the integration's own error. At the scenario's rtol 1e-6 contact time and jump height agree
// within 1e-5 relative (each is about that far from an rtol 1e-10 solution); at rtol 1e-8 to 1e-6
// (s, m)
SimulationResult run(const std::vector<std::string>& sets, IntegratorSpec::Jacobian jacobian, double rtol) {
  auto s = testing::compliant(sets);
  s->sim.integrator.jacobian = jacobian;
  s->sim.integrator.rtol = rtol;
  s->sim.integrator.atol = 1e-2 * rtol;
  return simulate(s->sim, initial_state(s->sim));
}

void expect_same_trajectory(const std::vector<std::string>& sets, const std::string& what) {
  using J = IntegratorSpec::Jacobian;
  for (double rtol : {1e-6, 1e-8}) {
    const SimulationResult a = run(sets, J::analytic, rtol), b = run(sets, J::difference_quotient, rtol);
    ASSERT_TRUE(a.taken_off && b.taken_off) << what;
    const double tol_t = rtol == 1e-6 ? 1e-5 * b.contact_time_s : 1e-6;
    const double tol_h = rtol == 1e-6 ? 1e-5 * std::fabs(b.jump_height_m) : 1e-6;
    EXPECT_NEAR(a.contact_time_s, b.contact_time_s, tol_t) << what << ", rtol " << rtol;
    EXPECT_NEAR(a.jump_height_m, b.jump_height_m, tol_h) << what << ", rtol " << rtol;
    EXPECT_LT(a.rhs_evaluations, 0.7 * b.rhs_evaluations) << what << ", rtol " << rtol;
  }
}

TEST(SimulationJacobian, DropJumpTrajectoryAsWithDifferenceQuotients) { expect_same_trajectory({}, "compliant, direct"); }
TEST(SimulationJacobian, DropJumpWithSecTrajectoryAsWithDifferenceQuotients) {
  expect_same_trajectory({"actuators.formulation=sec"}, "compliant, SEC");
}

}  // namespace
}  // namespace kanegen::simulate
