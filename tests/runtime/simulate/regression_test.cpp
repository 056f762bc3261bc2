// The scenario simulation against the reference driver written for the thesis model's names
// (tests/reference/legacy_drop_jump): the same data (the reference's setup is built from the resolved
// scenario), two implementations of the touchdown state, right-hand side and event loop. With the
// ankle convention computed the same way, every summary value and every time-series column agrees to
// 1e-9 relative (of the column's largest value). With the reference's own rounding of it (a 1-ulp
// difference in the touchdown ankle angle and the passive ankle moment's angle), the adaptive steps
// carry it to the size of the integration tolerance (rtol 1e-6), checked separately. The reference
// driver forms its Newton matrices from difference quotients, and so does the scenario simulation
// here (jacobian_test.cpp compares the analytic Jacobian's trajectory).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "legacy_drop_jump.h"
#include "thesis_scenario.h"

namespace kanegen::simulate {
namespace {

using testing::Scenario;

constexpr double kTol = 1e-9;

void expect_close(double a, double b, double scale, const std::string& what) {
  EXPECT_LE(std::fabs(a - b), kTol * std::max({std::fabs(b), scale, 1e-300})) << what << ": " << a << " vs " << b;
}

double metric(const SimulationResult& r, const std::string& name, const std::string& key = "") {
  const SimulationResult::Metric* m = r.metric(name);
  if (!m) throw std::out_of_range("no metric " + name);
  if (key.empty()) return m->values.at(0);
  for (std::size_t k = 0; k < m->keys.size(); ++k)
    if (m->keys[k] == key) return m->values[k];
  throw std::out_of_range("no key " + key);
}

Simulation with_difference_quotients(Simulation sim) {
  sim.integrator.jacobian = IntegratorSpec::Jacobian::difference_quotient;
  return sim;
}

// the largest relative difference over every column, for the report
double compare(const Scenario& s, const std::string& label) {
  const legacy::DropJumpSetup setup = legacy::setup_of(s.sim, true);
  const legacy::ModelState st_old = legacy::touchdown_state(s.model, setup.p, legacy::touchdown_of(s.file, s.sim, true));
  const ModelState st_new = initial_state(s.sim);
  for (int i = 0; i < s.model.nq(); ++i) expect_close(st_new.q[i], st_old.q[i], 1.0, "q " + s.model.q_names()[i]);
  for (int i = 0; i < s.model.nu(); ++i) expect_close(st_new.u[i], st_old.u[i], 1.0, "u " + s.model.u_names()[i]);
  const legacy::DropJumpResult o = legacy::simulate_drop_jump(s.model, setup, st_old, legacy::options_of(s.sim));
  const SimulationResult n = simulate(with_difference_quotients(s.sim), st_new);
  EXPECT_EQ(n.taken_off, o.taken_off);
  expect_close(n.contact_time_s, o.contact_time_s, 0, "contact time");
  expect_close(n.jump_height_m, o.jump_height_m, 0, "jump height");
  expect_close(n.standing_com_height_m, o.standing_com_height_m, 0, "standing CoM height");
  expect_close(metric(n, "peak_grf_vertical_N"), o.peak_grf_vertical_N, 0, "peak GRF");
  expect_close(metric(n, "time_of_peak_grf_s"), o.time_of_peak_grf_s, 0, "time of peak GRF");
  const char* pts[3] = {"toe", "mtp", "heel"};
  for (int i = 0; i < 3; ++i) {
    expect_close(metric(n, "max_compression_m", pts[i]), o.max_compression_m[i], 1e-6, std::string("compression ") + pts[i]);
    expect_close(metric(n, "max_horizontal_slip_m", pts[i]), o.max_horizontal_slip_m[i], 1e-6, std::string("slip ") + pts[i]);
  }
  const char* defs[8] = {"ankle", "knee", "hip", "mid_trunk", "shoulder", "shank_wobble", "thigh_wobble", "trunk_wobble"};
  for (int k = o.has_compliant_joints ? 0 : 5; k < 8; ++k)
    expect_close(metric(n, "max_deformation_m", defs[k]), o.max_deformation_m[k], 1e-6, std::string("deformation ") + defs[k]);
  const char* acc[5] = {"distal_shank", "proximal_shank", "distal_thigh", "l5", "c7"};
  for (int k = 0; k < 5; ++k)
    expect_close(metric(n, "peak_acceleration_pct_of_mtp", acc[k]), o.peak_acceleration_pct_of_mtp[k], 0, acc[k]);
  EXPECT_EQ(n.columns, o.columns);
  EXPECT_EQ(n.rows.size(), o.rows.size());
  double worst = 0;
  const std::size_t rows = std::min(n.rows.size(), o.rows.size());
  for (std::size_t c = 0; c < std::min(n.columns.size(), o.columns.size()); ++c) {
    double scale = 0, diff = 0;
    for (std::size_t k = 0; k < rows; ++k) {
      scale = std::max(scale, std::fabs(o.rows[k][c]));
      diff = std::max(diff, std::fabs(n.rows[k][c] - o.rows[k][c]));
    }
    EXPECT_LE(diff, kTol * std::max(scale, 1e-300)) << "column " << o.columns[c];
    if (scale > 0) worst = std::max(worst, diff / scale);
  }
  std::printf("%s: contact time %.6f / %.6f s, jump height %.6f / %.6f m, RHS %ld / %ld, largest column difference "
              "%.2e of the column's range\n",
              label.c_str(), n.contact_time_s, o.contact_time_s, n.jump_height_m, o.jump_height_m, n.rhs_evaluations,
              o.rhs_evaluations, worst);
  return worst;
}

TEST(ScenarioRegression, CompliantThesisRunEqualsReferenceDriver) { compare(*testing::compliant(), "compliant"); }
TEST(ScenarioRegression, PinThesisRunEqualsReferenceDriver) { compare(*testing::pin(), "pin"); }
TEST(ScenarioRegression, SecFormulationEqualsReferenceDriver) {
  compare(*testing::compliant({"actuators.formulation=sec"}), "compliant, SEC");
}

// the reference driver with its own rounding of the ankle convention: contact time, jump height and
// peak force within 1e-5 relative (the integration tolerance is 1e-6)
TEST(ScenarioRegression, ReferenceRoundingWithinIntegrationTolerance) {
  for (bool use_pin : {false, true}) {
    const auto s = use_pin ? testing::pin() : testing::compliant();
    const legacy::DropJumpSetup setup = legacy::setup_of(s->sim, false);
    const legacy::DropJumpResult o = legacy::simulate_drop_jump(
        s->model, setup, legacy::touchdown_state(s->model, setup.p, legacy::touchdown_of(s->file, s->sim, false)),
        legacy::options_of(s->sim));
    const SimulationResult n = simulate(with_difference_quotients(s->sim), initial_state(s->sim));
    const double dt = n.contact_time_s - o.contact_time_s, dh = n.jump_height_m - o.jump_height_m;
    std::printf("%s, reference rounding: contact time %+.2e s, jump height %+.2e m, peak GRF %+.2e N\n",
                s->model.name().c_str(), dt, dh, metric(n, "peak_grf_vertical_N") - o.peak_grf_vertical_N);
    EXPECT_LE(std::fabs(dt), 1e-5 * o.contact_time_s);
    EXPECT_LE(std::fabs(dh), 1e-5 * std::fabs(o.jump_height_m));
    EXPECT_LE(std::fabs(metric(n, "peak_grf_vertical_N") - o.peak_grf_vertical_N), 1e-5 * o.peak_grf_vertical_N);
  }
}

}  // namespace
}  // namespace kanegen::simulate
