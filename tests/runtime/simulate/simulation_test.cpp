// The thesis drop jump as scenario files: the touchdown state over a posture grid, contact forces
// off above ground, the right-hand side against forward dynamics with its own inputs, energy in
// flight, impulse-momentum through the landing, the Schur-complement solver against CVODE's dense
// LU, the smooth clamp against the exact clamp with events, and the optimised activations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "thesis_scenario.h"

namespace kanegen::simulate {
namespace {

using testing::column;
using testing::lifted;
using testing::state_vector;

// the touchdown state over a grid of postures: the forefoot points forward from the MTP with the toe
// 3 mm above it, the MTP on the ground and q22 in (-pi, pi]; postures it cannot build are refused
// with a message, never built on the other root (the forefoot pointing back) or 2 pi away (which
// once gave 2e17 N m of passive MTP torque at (10, 40, 35) deg)
TEST(InitialState, ForefootPointsForwardOverAPostureGrid) {
  auto s = testing::compliant();
  int built = 0, refused = 0;
  for (double hip : {10.0, 30.0, 50.0})
    for (double knee : {10.0, 20.0, 40.0, 50.0})
      for (double ankle : {-5.0, 15.0, 35.0}) {
        s->file.set_number("initial.joint_angles_deg.hip", hip);
        s->file.set_number("initial.joint_angles_deg.knee", knee);
        s->file.set_number("initial.joint_angles_deg.ankle", ankle);
        s->resolve();
        ModelState st;
        try {
          st = initial_state(s->sim);
        } catch (const ScenarioError& e) {
          EXPECT_NE(std::string(e.what()).find("initial state"), std::string::npos) << e.what();
          ++refused;
          continue;
        }
        ++built;
        SimulationRhs rhs(s->sim);
        const std::vector<double> y = state_vector(rhs, s->model, st, 0.0);
        std::vector<biomech::PointState> ps(3);
        rhs.points(0.0, y.data(), ps);
        const double q22 = st.q[s->model.q_index("q22")];
        SCOPED_TRACE(::testing::Message() << "hip " << hip << " knee " << knee << " ankle " << ankle << " q22 " << q22);
        EXPECT_GT(q22, -M_PI);
        EXPECT_LE(q22, M_PI);
        EXPECT_NEAR(ps[0].y, 0.0, 1e-12);            // toe at x = 0
        EXPECT_NEAR(ps[1].z, 0.0, 1e-12);            // MTP on the ground
        EXPECT_NEAR(ps[0].z - ps[1].z, 0.003, 1e-12);
        EXPECT_GT(ps[0].y, ps[1].y);                 // the toe anterior of the MTP
        EXPECT_GE(ps[2].z, 0.0);                     // the heel not below ground
      }
  EXPECT_GT(built, 20);
  EXPECT_GT(refused, 0);
}

// with element = ["mtp", "heel"] the lowest of the two touches: postures that tilt the heel below
// the MTP (dorsiflexed ankles) land on the heel instead of being refused, the others as before
TEST(InitialState, LowestOfSeveralGroundElementsTouches) {
  const std::string path = ::testing::TempDir() + "/heel_or_mtp.toml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "format = \"kanegen.scenario/1\"\ninclude = [\"%s/drop_jump.toml\"]\n"
                    "[initial.ground]\nelement = [\"mtp\", \"heel\"]\n", testing::kThesis.c_str());
    std::fclose(f);
  }
  testing::Scenario either(kanegen_model_drop_jump_compliant(), path);
  auto mtp_only = testing::compliant();
  int on_heel = 0, on_mtp = 0;
  for (double knee : {10.0, 20.0, 40.0})
    for (double ankle : {-10.0, -5.0, 15.0, 35.0}) {
      for (testing::Scenario* s : {&either, mtp_only.get()}) {
        s->file.set_number("initial.joint_angles_deg.knee", knee);
        s->file.set_number("initial.joint_angles_deg.ankle", ankle);
        s->resolve();
      }
      SCOPED_TRACE(::testing::Message() << "knee " << knee << " ankle " << ankle);
      const ModelState st = initial_state(either.sim);
      SimulationRhs rhs(either.sim);
      std::vector<biomech::PointState> ps(3);
      rhs.points(0.0, state_vector(rhs, either.model, st, 0.0).data(), ps);
      EXPECT_NEAR(std::min(ps[1].z, ps[2].z), 0.0, 1e-12);  // the lower of MTP and heel on the ground
      EXPECT_GE(std::max(ps[1].z, ps[2].z), 0.0);
      EXPECT_NEAR(ps[0].z - ps[1].z, 0.003, 1e-12);         // the toe clearance from the MTP as before
      if (ps[2].z < ps[1].z) {
        ++on_heel;
        EXPECT_THROW(initial_state(mtp_only->sim), ScenarioError);  // the MTP alone puts the heel below
      } else {
        ++on_mtp;
        const ModelState base = initial_state(mtp_only->sim);
        for (std::size_t i = 0; i < st.q.size(); ++i) EXPECT_EQ(st.q[i], base.q[i]) << i;
      }
    }
  EXPECT_GT(on_heel, 0);
  EXPECT_GT(on_mtp, 0);
}

TEST(SimulationRhs, ContactForcesZeroAboveGround) {
  const auto s = testing::compliant();
  const Model& m = s->model;
  SimulationRhs rhs(s->sim);
  for (double lift : {1e-4, 0.01, 0.2}) {
    std::vector<double> y = state_vector(rhs, m, lifted(s->sim, lift), 0.0), yd(rhs.size());
    ASSERT_EQ(rhs.evaluate(0, y.data(), yd.data()), 0);
    for (const char* n : {"ry1", "rz1", "ry3", "rz3", "ry5", "rz5"}) EXPECT_EQ(rhs.inputs()[m.input_index(n)], 0.0) << n;
  }
  // and pushing back: MTP 3 mm below ground
  std::vector<double> y = state_vector(rhs, m, lifted(s->sim, -0.003), 0.0), yd(rhs.size());
  ASSERT_EQ(rhs.evaluate(0, y.data(), yd.data()), 0);
  EXPECT_GT(rhs.inputs()[m.input_index("rz3")], 0.0);
  EXPECT_EQ(rhs.inputs()[m.input_index("rz5")], 0.0);  // heel above ground
}

void expect_rhs_is_forward_dynamics(const testing::Scenario& s) {
  const Model& m = s.model;
  SimulationRhs rhs(s.sim);
  const ModelState st = lifted(s.sim, -0.004);  // in contact: ground forces, torques, passive all nonzero
  std::vector<double> y = state_vector(rhs, m, st, 0.01), yd(rhs.size());
  ASSERT_EQ(rhs.evaluate(0.01, y.data(), yd.data()), 0);
  const std::vector<double> r = rhs.inputs();
  EXPECT_NE(r[m.input_index("rz3")], 0.0);
  EXPECT_NE(r[m.input_index("rknetq")], 0.0);
  Data d(m);
  ASSERT_TRUE(forward_dynamics(m, d, 0.01, st.q.data(), st.u.data(), r.data(), s.sim.p.data()));
  for (int i = 0; i < m.nq(); ++i) EXPECT_EQ(yd[i], d.qdot[i]) << i;
  for (int i = 0; i < m.nu(); ++i) EXPECT_EQ(yd[m.nq() + i], d.udot[i]) << i;
  if (s.sim.actuators.sec) {
    // at the SEC touchdown state the SEC torques equal the direct ones
    Simulation direct_sim = s.sim;
    direct_sim.actuators.sec = false;
    SimulationRhs direct(direct_sim);
    std::vector<double> y2(direct.size()), yd2(direct.size());
    std::copy(y.begin(), y.begin() + m.nq() + m.nu(), y2.begin());
    ASSERT_EQ(direct.evaluate(0.01, y2.data(), yd2.data()), 0);
    for (const char* n : {"rmtptq", "ranktq", "rknetq", "rhiptq", "rshotq", "relbtq"})
      EXPECT_NEAR(direct.inputs()[m.input_index(n)], r[m.input_index(n)], 1e-6 * (1 + std::fabs(r[m.input_index(n)]))) << n;
  }
}

TEST(SimulationRhs, EqualsForwardDynamicsWithItsInputsCompliantSec) {
  expect_rhs_is_forward_dynamics(*testing::compliant({"actuators.formulation=sec"}));
}
TEST(SimulationRhs, EqualsForwardDynamicsWithItsInputsPinDirect) { expect_rhs_is_forward_dynamics(*testing::pin()); }

// with torques, passive moments and damping off, energy is conserved until the first contact
void expect_energy_conserved_until_contact(testing::Scenario& s) {
  for (const char* n : {"kd6", "kd7", "kd8", "kd9", "kd11", "kd13", "kd15", "kd16"}) s.file.set_number(std::string("model.") + n, 0);
  for (const char* a : {"actuators.enabled=false", "passive.riener_edrich1999.enabled=false", "passive.mtp.enabled=false",
                        "integrator.rtol=1e-10", "integrator.atol=1e-12", "events.t_end_s=0.3", "events.stop_at_takeoff=false"})
    s.file.set(a);
  s.resolve();
  const Model& m = s.model;
  ModelState st = lifted(s.sim, 0.25);  // 25 cm above ground, falling at 3.4 m/s
  for (const char* n : {"u7", "u9", "u11", "u19", "u26"}) {  // give the springs something to do
    const int i = m.u_index(n);
    if (i >= 0) st.u[i] = 0.5;
  }
  const SimulationResult r = simulate(s.sim, st);
  ASSERT_TRUE(std::isfinite(r.first_touchdown_s));
  EXPECT_GT(r.first_touchdown_s, 0.04);
  EXPECT_LT(r.first_touchdown_s, 0.1);
  const std::size_t ie = column(r, "energy_total_J"), ik = column(r, "ke_J"), ig = column(r, "grf_z_N");
  const double e0 = r.rows.front()[ie], ke0 = r.rows.front()[ik];
  double drift = 0;
  int n = 0;
  for (const auto& row : r.rows) {
    if (row[0] >= r.first_touchdown_s) break;
    drift = std::max(drift, std::fabs(row[ie] - e0));
    EXPECT_EQ(row[ig], 0.0);
    ++n;
  }
  EXPECT_GT(n, 30);
  std::printf("%s: energy drift %.3e J (KE %.1f J) over %d ms of flight, touchdown at %.4f s\n", m.name().c_str(),
              drift, ke0, n, r.first_touchdown_s);
  EXPECT_LT(drift, 1e-6 * ke0);
}

TEST(Simulation, EnergyConservedInFlightCompliant) { expect_energy_conserved_until_contact(*testing::compliant()); }
TEST(Simulation, EnergyConservedInFlightPin) { expect_energy_conserved_until_contact(*testing::pin()); }

// the thesis run of the compliant scenario, simulated once for the tests below
struct ThesisRun {
  std::unique_ptr<testing::Scenario> s = testing::compliant();
  ModelState st = initial_state(s->sim);
  SimulationResult r = simulate(s->sim, st);
};
const ThesisRun& thesis_run() {
  static const ThesisRun run;
  return run;
}

// the thesis run itself: physics checks only (not the thesis numbers)
TEST(Simulation, ThesisRunTakesOff) {
  const SimulationResult& r = thesis_run().r;
  ASSERT_TRUE(r.taken_off);
  EXPECT_GE(r.contact_time_s, 0.2);
  EXPECT_GT(r.metric("peak_grf_vertical_N")->values[0], 700.0);  // more than body weight
  EXPECT_FALSE(r.rows.empty());
  EXPECT_NEAR(r.rows[1][0] - r.rows[0][0], 1e-3, 1e-12);
}

// total mass (kg) from the model's own momentum output at the state st
double total_mass(const Model& m, const Simulation& s, const ModelState& st) {
  std::vector<double> y(m.ny()), z(m.nu(), 0.0), in(m.nr(), 0.0);
  m.abi().outputs(0.0, st.q.data(), st.u.data(), z.data(), in.data(), s.p.data(), y.data());
  return y[m.output_index("LMOM_y")] / y[m.output_index("vocm_y")];
}

// impulse-momentum from touchdown to take-off at every sample, with the ground impulse the
// simulation integrates (a quadrature of the applied ground force, so impacts between samples
// count): Delta v_CoM = J / m, minus g t vertically, to 2e-3 m/s
void expect_momentum_balance(const Model& m, const Simulation& s, const ModelState& st, const SimulationResult& r) {
  const double mass = total_mass(m, s, st), g = std::fabs(s.p[m.parameter_index("g")]);
  const std::size_t it = column(r, "time_s"), ivy = column(r, "com_vy_m_s"), ivx = column(r, "com_vx_m_s"),
                    ijy = column(r, "impulse_y_Ns"), ijz = column(r, "impulse_z_Ns");
  for (const auto& row : r.rows) {
    EXPECT_NEAR(row[ivy] - r.rows[0][ivy], row[ijz] / mass - g * row[it], 2e-3) << "t = " << row[it];
    EXPECT_NEAR(row[ivx] - r.rows[0][ivx], row[ijy] / mass, 2e-3) << "t = " << row[it];
  }
}

// ground force only with a point below ground, and the CoM velocity change equals the ground
// impulse over the mass minus g t (Newton, both directions)
TEST(Simulation, ThesisRunObeysContactAndMomentum) {
  const ThesisRun& run = thesis_run();
  const Model& m = run.s->model;
  const SimulationResult& r = run.r;
  ASSERT_TRUE(r.taken_off);
  EXPECT_NEAR(total_mass(m, run.s->sim, run.st), 88.6, 1.5);  // the subject (§3.3: 88.6 kg) with shoes
  const std::size_t it = column(r, "time_s"), ifz = column(r, "grf_z_N"), ify = column(r, "grf_y_N"),
                    ic = column(r, "compression_toe_m");
  for (const auto& row : r.rows)
    if (row[ic] == 0 && row[ic + 1] == 0 && row[ic + 2] == 0) {
      EXPECT_EQ(row[ifz], 0.0) << "vertical ground force without contact at t = " << row[it];
      EXPECT_EQ(row[ify], 0.0) << "horizontal ground force without contact at t = " << row[it];
    }
  expect_momentum_balance(m, run.s->sim, run.st, r);
}

// the Schur-complement Newton solver (cvode_session.cpp) against CVODE's own dense LU: the same
// first 60 ms of the thesis run (impact included) to well inside the integration tolerance
TEST(Simulation, SecondOrderSolverMatchesDenseLu) {
  const auto a = testing::compliant({"events.t_end_s=0.06"});
  const auto b = testing::compliant({"events.t_end_s=0.06", "integrator.second_order_solver=false"});
  const SimulationResult ra = simulate(a->sim, initial_state(a->sim)), rb = simulate(b->sim, initial_state(b->sim));
  ASSERT_EQ(ra.rows.size(), rb.rows.size());
  const std::size_t ivy = column(ra, "com_vy_m_s"), ifz = column(ra, "grf_z_N"), ik = column(ra, "knee_rad");
  for (std::size_t k = 0; k < ra.rows.size(); ++k) {
    EXPECT_NEAR(ra.rows[k][ivy], rb.rows[k][ivy], 1e-4) << "t = " << ra.rows[k][0];
    EXPECT_NEAR(ra.rows[k][ik], rb.rows[k][ik], 1e-4) << "t = " << ra.rows[k][0];
    EXPECT_NEAR(ra.rows[k][ifz], rb.rows[k][ifz], 1e-3 * (100 + std::abs(rb.rows[k][ifz]))) << "t = " << ra.rows[k][0];
  }
}

// the 1 N C1 ramp clamp of the data file against the exact clamp with its switching events (a second
// formulation of the same contact): the pin thesis run, whose toe slides along the clamp late in
// contact, agrees in take-off, jump height and the CoM velocity at every sample
TEST(Simulation, SmoothClampMatchesExactClampWithEvents) {
  const auto smooth = testing::pin();
  ASSERT_EQ(smooth->sim.ground.options.clamp_smoothing_N, 1.0);  // models/drop_jump/data/ground_contact.toml
  const auto exact = testing::pin({"ground.clamp_smoothing_N=0"});
  const SimulationResult rs = simulate(smooth->sim, initial_state(smooth->sim));
  const SimulationResult re = simulate(exact->sim, initial_state(exact->sim));
  ASSERT_TRUE(rs.taken_off);
  ASSERT_TRUE(re.taken_off);
  EXPECT_NEAR(rs.contact_time_s, re.contact_time_s, 1e-3);
  EXPECT_NEAR(rs.jump_height_m, re.jump_height_m, 1e-3);
  const std::size_t ivy = column(rs, "com_vy_m_s"), ifz = column(rs, "grf_z_N");
  const std::size_t n = std::min(rs.rows.size(), re.rows.size()) - 1;  // the take-off rows may differ in time
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(rs.rows[k][ivy], re.rows[k][ivy], 1e-3) << "t = " << rs.rows[k][0];
    EXPECT_NEAR(rs.rows[k][ifz], re.rows[k][ifz], 5 + 1e-3 * std::abs(re.rows[k][ifz])) << "t = " << rs.rows[k][0];
  }
  EXPECT_GT(re.events, rs.events);  // the exact clamp's switching points are events
}

// the same model and touchdown state with the activations the jump-height optimiser found
// (examples/thesis/activations_max_jump.toml, laid over the scenario): the model can jump. It lands
// heel and all, leaves the ground moving up, and keeps the momentum balance to take-off.
TEST(Simulation, OptimisedActivationsJump) {
  testing::Scenario s(kanegen_model_drop_jump_compliant(), testing::kThesis + "/drop_jump_max_jump.toml");
  const ModelState st = initial_state(s.sim);
  const SimulationResult r = simulate(s.sim, st);
  ASSERT_TRUE(r.taken_off);
  EXPECT_GT(r.contact_time_s, 0.2);
  EXPECT_GT(r.takeoff_com_vy, 1.0);
  EXPECT_GT(r.jump_height_m, 0.3);
  EXPECT_GT(r.metric("max_compression_m")->values[2], 0.0);  // the heel lands
  expect_momentum_balance(s.model, s.sim, st, r);
}

// what the thesis run should show and does not (docs/simulation.md, "Why the thesis run does not
// jump"): the model leaves the ground moving up. Disabled: the Appendix 5 activations, fitted with
// the subject's touchdown state, collapse from the estimated one (no posture of the scan jumps),
// while optimised activations jump (OptimisedActivationsJump above).
TEST(Simulation, DISABLED_ThesisRunTakesOffMovingUp) {
  const SimulationResult& r = thesis_run().r;
  ASSERT_TRUE(r.taken_off);
  EXPECT_GT(r.takeoff_com_vy, 0.0);
  EXPECT_GT(r.jump_height_m, 0.0);
}

}  // namespace
}  // namespace kanegen::simulate
