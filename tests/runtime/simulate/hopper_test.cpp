// The second layout, from files alone: the four-segment hopper (models/hopper/hopper.toml) and its
// scenarios (examples/hopper). It lands and hops with the impulse-momentum balance kept; a rigid
// drop touches down at the closed-form time; with torques off, energy is conserved in flight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hopper.h"
#include "thesis_scenario.h"

namespace kanegen::simulate {
namespace {

using testing::column;

const std::string kHopper = KANEGEN_HOPPER_EXAMPLES;

std::unique_ptr<testing::Scenario> hopper(const std::vector<std::string>& sets = {}) {
  return std::make_unique<testing::Scenario>(kanegen_model_hopper(), kHopper + "/landing.toml", sets);
}

double mass(const Model& m, const Simulation& s) {
  double total = 0;
  for (const char* n : {"m_trunk", "m_thigh", "m_shank", "m_foot"}) total += s.p[m.parameter_index(n)];
  return total;
}

// impulse-momentum at every sample: Delta v_CoM = J / m (minus g t vertically), to 2e-3 m/s
void expect_momentum_balance(const Model& m, const Simulation& s, const SimulationResult& r) {
  const double mt = mass(m, s), g = s.p[m.parameter_index("g")];
  const std::size_t it = column(r, "time_s"), ivx = column(r, "com_vx_m_s"), ivy = column(r, "com_vy_m_s"),
                    ijx = column(r, "impulse_y_Ns"), ijy = column(r, "impulse_z_Ns");
  double worst = 0;
  for (const auto& row : r.rows) {
    const double ey = row[ivy] - r.rows[0][ivy] - (row[ijy] / mt - g * row[it]);
    const double ex = row[ivx] - r.rows[0][ivx] - row[ijx] / mt;
    worst = std::max({worst, std::fabs(ex), std::fabs(ey)});
  }
  std::printf("hopper: impulse-momentum balance within %.2e m/s over %zu samples\n", worst, r.rows.size());
  EXPECT_LT(worst, 2e-3);
}

TEST(Hopper, LandsAndHopsWithMomentumKept) {
  const auto s = hopper();
  EXPECT_EQ(s->sim.contacts.size(), 2u);
  EXPECT_EQ(s->sim.actuators.generators.generators.size(), 6u);
  const SimulationResult r = simulate(s->sim, initial_state(s->sim));
  const double weight = mass(s->model, s->sim) * 9.81;
  std::printf("hopper: contact %.4f s, take-off CoM vy %.3f m/s, peak GRF %.0f N (%.1f body weights)\n",
              r.contact_time_s, r.takeoff_com_vy, r.metric("peak_grf_vertical_N")->values[0],
              r.metric("peak_grf_vertical_N")->values[0] / weight);
  EXPECT_EQ(r.first_touchdown_s, 0.0);
  ASSERT_TRUE(r.taken_off);
  EXPECT_GE(r.contact_time_s, 0.1);
  EXPECT_GT(r.takeoff_com_vy, 0.0);  // it leaves the ground moving up
  EXPECT_GT(r.metric("peak_grf_vertical_N")->values[0], 2 * weight);
  EXPECT_GT(r.metric("max_compression_m")->values[0], 0.0);  // the toe and
  EXPECT_GT(r.metric("max_compression_m")->values[1], 0.0);  // the heel land
  expect_momentum_balance(s->model, s->sim, r);
}

// torques and passive moments off, joints still: the body falls rigidly from the toe 0.1 m above the
// ground and touches down at sqrt(2 h / g) (the toe is the lowest point while the foot is tilted)
TEST(Hopper, RigidDropTouchesDownAtTheClosedFormTime) {
  const auto s = hopper({"actuators.enabled=false", "passive.riener_edrich1999.enabled=false",
                         "initial.ground.height_m=0.1", "initial.com_velocity.y=0", "integrator.rtol=1e-10",
                         "integrator.atol=1e-12"});
  const SimulationResult r = simulate(s->sim, initial_state(s->sim));
  const double t = std::sqrt(2 * 0.1 / 9.81);
  std::printf("hopper: touchdown at %.9f s, closed form %.9f s\n", r.first_touchdown_s, t);
  EXPECT_NEAR(r.first_touchdown_s, t, 1e-6);
  const std::size_t igy = column(r, "grf_y_N");
  for (const auto& row : r.rows)
    if (row[0] < t - 1e-6) EXPECT_EQ(row[igy], 0.0);
}

// torques off: energy is conserved in flight, with the joints swinging
TEST(Hopper, EnergyConservedInFlight) {
  const auto s = hopper({"actuators.enabled=false", "passive.riener_edrich1999.enabled=false",
                         "initial.ground.height_m=0.3", "initial.com_velocity.y=1.0", "integrator.rtol=1e-10",
                         "integrator.atol=1e-12", "initial.joint_rates_deg_s.knee=200"});
  const SimulationResult r = simulate(s->sim, initial_state(s->sim));
  ASSERT_TRUE(std::isfinite(r.first_touchdown_s));
  const std::size_t ie = column(r, "energy_J"), ik = column(r, "ke_J");
  double drift = 0;
  int n = 0;
  for (const auto& row : r.rows) {
    if (row[0] >= r.first_touchdown_s) break;
    drift = std::max(drift, std::fabs(row[ie] - r.rows[0][ie]));
    ++n;
  }
  std::printf("hopper: energy drift %.2e J (KE %.1f J) over %d ms of flight\n", drift, r.rows[0][ik], n);
  EXPECT_GT(n, 100);
  EXPECT_LT(drift, 1e-6 * r.rows[0][ik]);
}

}  // namespace
}  // namespace kanegen::simulate
