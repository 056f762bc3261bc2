// The drop-jump simulation driver (runtime/simulate): take-off logic on a synthetic trajectory,
// contact forces off above ground, the RHS against forward_dynamics with its own inputs, and energy
// conservation in flight with torques and damping off (until the first contact).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "drop_jump_compliant.h"
#include "drop_jump_pin.h"
#include "kanegen/biomech/data.h"
#include "kanegen/simulate/drop_jump.h"

namespace kanegen::simulate {
namespace {

const std::string kData = KANEGEN_DROP_JUMP_DATA;
const std::string kExamples = KANEGEN_THESIS_EXAMPLES;

DropJumpSetup thesis_setup(const Model& m) { return load_thesis_setup(kData, m); }

ModelState thesis_state(const Model& m, const DropJumpSetup& s, double lift) {
  ModelState st = touchdown_state(m, s.p, load_touchdown(kData + "/touchdown.toml"));
  st.q[m.q_index("q2")] += lift;
  return st;
}

// the touchdown state over a grid of postures: the forefoot points forward from the MTP with the toe
// 3 mm above it, the MTP on the ground and q22 in (-pi, pi]; postures it cannot build are refused
// with a message, never built on the other root (the forefoot pointing back) or 2 pi away (which
// once gave 2e17 N m of passive MTP torque at (10, 40, 35) deg)
TEST(TouchdownState, ForefootPointsForwardOverAPostureGrid) {
  const Model m(kanegen_model_drop_jump_compliant());
  const DropJumpSetup s = thesis_setup(m);
  const TouchdownPosture base = load_touchdown(kData + "/touchdown.toml");
  DropJumpRhs rhs(m, s, DropJumpOptions{});
  int built = 0, refused = 0;
  for (double hip : {10.0, 30.0, 50.0})
    for (double knee : {10.0, 20.0, 40.0, 50.0})
      for (double ankle : {-5.0, 15.0, 35.0}) {
        TouchdownPosture td = base;
        td.hip_flexion_deg = hip;
        td.knee_flexion_deg = knee;
        td.ankle_plantar_flexion_deg = ankle;
        ModelState st;
        try {
          st = touchdown_state(m, s.p, td);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("touchdown"), std::string::npos) << e.what();
          ++refused;
          continue;
        }
        ++built;
        std::vector<double> y(rhs.size(), 0.0);
        std::copy(st.q.begin(), st.q.end(), y.begin());
        std::copy(st.u.begin(), st.u.end(), y.begin() + m.nq());
        std::array<biomech::PointState, 3> ps;
        rhs.points(0.0, y.data(), ps);
        const double q22 = st.q[m.q_index("q22")];
        SCOPED_TRACE(testing::Message() << "hip " << hip << " knee " << knee << " ankle " << ankle << " q22 " << q22);
        EXPECT_GT(q22, -M_PI);
        EXPECT_LE(q22, M_PI);
        EXPECT_NEAR(ps[0].y, 0.0, 1e-12);           // toe at x = 0
        EXPECT_NEAR(ps[1].z, 0.0, 1e-12);           // MTP on the ground
        EXPECT_NEAR(ps[0].z - ps[1].z, td.toe_clearance_m, 1e-12);
        EXPECT_GT(ps[0].y, ps[1].y);                // the toe anterior of the MTP
        EXPECT_GE(ps[2].z, 0.0);                    // the heel not below ground
      }
  EXPECT_GT(built, 20);
  EXPECT_GT(refused, 0);
}

// contact flags of a synthetic trajectory: z(t) for each point, sampled every 1 ms
TEST(Takeoff, SyntheticTrajectory) {
  // contact 0-50 ms, a 20 ms flight, contact to 0.312 s with the heel lifting at 0.25 s, then flight
  auto z = [](int i, double t) {
    if (t >= 0.050 && t < 0.070) return 0.01;
    if (i == kHeel && t >= 0.25) return 0.02;
    if (t >= 0.312) return 0.01;
    return -0.005;
  };
  TakeoffTracker tr(0.2);
  tr.start(0.0, {true, true, true});
  double t_off = -1;
  for (int k = 1; k <= 600 && t_off < 0; ++k) {
    const double t = k * 1e-3;
    const std::array<bool, 3> c{z(0, t) <= 0, z(1, t) <= 0, z(2, t) <= 0};
    if (tr.update(t, c)) t_off = t;
  }
  EXPECT_NEAR(t_off, 0.312, 1e-12);
  EXPECT_NEAR(tr.takeoff_time(), 0.312, 1e-12);
  EXPECT_EQ(tr.flights_before_min(), 1);
  EXPECT_NEAR(tr.flight_time_before_min(), 0.020, 1e-12);
  // further updates change nothing
  EXPECT_TRUE(tr.update(0.4, {true, true, true}));
  EXPECT_NEAR(tr.takeoff_time(), 0.312, 1e-12);
}

TEST(Takeoff, FlightAcrossMinimumTimeEndsAtMinimumTime) {
  TakeoffTracker tr(0.2);
  tr.start(0.0, {false, true, false});
  EXPECT_FALSE(tr.update(0.1, {false, false, true}));
  EXPECT_FALSE(tr.update(0.19, {false, false, false}));  // flight before 0.2: continues
  EXPECT_FALSE(tr.taken_off());
  EXPECT_TRUE(tr.update(0.2, {false, false, false}));    // still airborne at 0.2: take-off
  EXPECT_NEAR(tr.takeoff_time(), 0.2, 1e-15);
  EXPECT_NEAR(tr.flight_time_before_min(), 0.01, 1e-12);
  EXPECT_EQ(tr.flights_before_min(), 1);
}

TEST(DropJumpRhs, ContactForcesZeroAboveGround) {
  Model m(kanegen_model_drop_jump_compliant());
  DropJumpSetup s = thesis_setup(m);
  DropJumpRhs rhs(m, s, DropJumpOptions{});
  for (double lift : {1e-4, 0.01, 0.2}) {
    ModelState st = thesis_state(m, s, lift);
    std::vector<double> y(rhs.size()), yd(rhs.size());
    std::copy(st.q.begin(), st.q.end(), y.begin());
    std::copy(st.u.begin(), st.u.end(), y.begin() + m.nq());
    rhs.init_sec(0, y.data());
    ASSERT_EQ(rhs.evaluate(0, y.data(), yd.data()), 0);
    for (const char* n : {"ry1", "rz1", "ry3", "rz3", "ry5", "rz5"}) EXPECT_EQ(rhs.inputs()[m.input_index(n)], 0.0) << n;
  }
  // and pushing back: MTP 3 mm below ground
  ModelState st = thesis_state(m, s, -0.003);
  std::vector<double> y(rhs.size()), yd(rhs.size());
  std::copy(st.q.begin(), st.q.end(), y.begin());
  std::copy(st.u.begin(), st.u.end(), y.begin() + m.nq());
  rhs.init_sec(0, y.data());
  ASSERT_EQ(rhs.evaluate(0, y.data(), yd.data()), 0);
  EXPECT_GT(rhs.inputs()[m.input_index("rz3")], 0.0);
  EXPECT_EQ(rhs.inputs()[m.input_index("rz5")], 0.0);  // heel above ground
}

void expect_rhs_is_forward_dynamics(const kanegen_model_abi* abi, bool sec) {
  Model m(abi);
  DropJumpSetup s = thesis_setup(m);
  DropJumpOptions opt;
  opt.sec = sec;
  DropJumpRhs rhs(m, s, opt);
  ModelState st = thesis_state(m, s, -0.004);  // in contact: ground forces, torques, passive all nonzero
  std::vector<double> y(rhs.size()), yd(rhs.size());
  std::copy(st.q.begin(), st.q.end(), y.begin());
  std::copy(st.u.begin(), st.u.end(), y.begin() + m.nq());
  rhs.init_sec(0.01, y.data());
  ASSERT_EQ(rhs.evaluate(0.01, y.data(), yd.data()), 0);
  const std::vector<double> r = rhs.inputs();
  EXPECT_NE(r[m.input_index("rz3")], 0.0);
  EXPECT_NE(r[m.input_index("rknetq")], 0.0);
  Data d(m);
  ASSERT_TRUE(forward_dynamics(m, d, 0.01, st.q.data(), st.u.data(), r.data(), s.p.data()));
  for (int i = 0; i < m.nq(); ++i) EXPECT_EQ(yd[i], d.qdot[i]) << i;
  for (int i = 0; i < m.nu(); ++i) EXPECT_EQ(yd[m.nq() + i], d.udot[i]) << i;
  if (sec) {
    // at the SEC touchdown state the SEC torques equal the direct ones
    DropJumpOptions od = opt;
    od.sec = false;
    DropJumpRhs direct(m, s, od);
    std::vector<double> y2(direct.size()), yd2(direct.size());
    std::copy(y.begin(), y.begin() + direct.size(), y2.begin());
    ASSERT_EQ(direct.evaluate(0.01, y2.data(), yd2.data()), 0);
    for (const char* n : {"rmtptq", "ranktq", "rknetq", "rhiptq", "rshotq", "relbtq"})
      EXPECT_NEAR(direct.inputs()[m.input_index(n)], r[m.input_index(n)], 1e-6 * (1 + std::fabs(r[m.input_index(n)]))) << n;
  }
}

TEST(DropJumpRhs, EqualsForwardDynamicsWithItsInputsCompliantSec) { expect_rhs_is_forward_dynamics(kanegen_model_drop_jump_compliant(), true); }
TEST(DropJumpRhs, EqualsForwardDynamicsWithItsInputsPinDirect) { expect_rhs_is_forward_dynamics(kanegen_model_drop_jump_pin(), false); }

void expect_energy_conserved_until_contact(const kanegen_model_abi* abi) {
  Model m(abi);
  DropJumpSetup s = thesis_setup(m);
  for (const char* n : {"kd6", "kd7", "kd8", "kd9", "kd11", "kd13", "kd15", "kd16"}) {
    const int i = m.parameter_index(n);
    if (i >= 0) s.p[i] = 0;
  }
  DropJumpOptions opt;
  opt.torques = false;
  opt.passive = false;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.t_end = 0.3;
  opt.stop_at_takeoff = false;
  ModelState st = thesis_state(m, s, 0.25);  // 25 cm above ground, falling at 3.7 m/s
  // give the springs something to do
  for (const char* n : {"u7", "u9", "u11", "u19", "u26"}) {
    const int i = m.u_index(n);
    if (i >= 0) st.u[i] = 0.5;
  }
  const DropJumpResult r = simulate_drop_jump(m, s, st, opt);
  ASSERT_TRUE(std::isfinite(r.first_touchdown_s));
  EXPECT_GT(r.first_touchdown_s, 0.04);
  EXPECT_LT(r.first_touchdown_s, 0.1);
  int ie = -1, ik = -1;
  for (size_t c = 0; c < r.columns.size(); ++c) {
    if (r.columns[c] == "energy_total_J") ie = static_cast<int>(c);
    if (r.columns[c] == "ke_J") ik = static_cast<int>(c);
  }
  ASSERT_GE(ie, 0);
  const double e0 = r.rows.front()[ie], ke0 = r.rows.front()[ik];
  double drift = 0;
  int n = 0;
  for (const auto& row : r.rows) {
    if (row[0] >= r.first_touchdown_s) break;
    drift = std::max(drift, std::fabs(row[ie] - e0));
    ++n;
  }
  EXPECT_GT(n, 30);
  std::printf("%s: energy drift %.3e J (KE %.1f J) over %d ms of flight, touchdown at %.4f s\n", m.name().c_str(),
              drift, ke0, n, r.first_touchdown_s);
  EXPECT_LT(drift, 1e-6 * ke0);
  // all grf zero in flight
  int ig = -1;
  for (size_t c = 0; c < r.columns.size(); ++c)
    if (r.columns[c] == "grf_z_N") ig = static_cast<int>(c);
  for (const auto& row : r.rows)
    if (row[0] < r.first_touchdown_s) EXPECT_EQ(row[ig], 0.0);
}

TEST(DropJump, EnergyConservedInFlightCompliant) { expect_energy_conserved_until_contact(kanegen_model_drop_jump_compliant()); }
TEST(DropJump, EnergyConservedInFlightPin) { expect_energy_conserved_until_contact(kanegen_model_drop_jump_pin()); }

// the thesis run of the compliant model (Table 7.10, Appendix 5), simulated once for the tests below
struct ThesisRun {
  Model m{kanegen_model_drop_jump_compliant()};
  DropJumpSetup s = thesis_setup(m);
  ModelState st = thesis_state(m, s, 0.0);
  DropJumpResult r = simulate_drop_jump(m, s, st);
};
const ThesisRun& thesis_run() {
  static const ThesisRun run;
  return run;
}

// the thesis run itself: physics checks only (not the thesis numbers)
TEST(DropJump, ThesisRunTakesOff) {
  const DropJumpResult& r = thesis_run().r;
  ASSERT_TRUE(r.taken_off);
  EXPECT_GE(r.contact_time_s, 0.2);
  EXPECT_GT(r.peak_grf_vertical_N, 700.0);  // more than body weight
  EXPECT_FALSE(r.rows.empty());
  EXPECT_NEAR(r.rows[1][0] - r.rows[0][0], 1e-3, 1e-12);
}

// column index of a time-series name
std::size_t col(const DropJumpResult& r, const std::string& n) {
  for (std::size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == n) return i;
  ADD_FAILURE() << "no column " << n;
  return 0;
}

// total mass (kg) from the model's own momentum output at the state st
double total_mass(const Model& m, const DropJumpSetup& s, const ModelState& st) {
  std::vector<double> y(m.ny()), z(m.nu(), 0.0), in(m.nr(), 0.0);
  m.abi().outputs(0.0, st.q.data(), st.u.data(), z.data(), in.data(), s.p.data(), y.data());
  return y[m.output_index("LMOM_y")] / y[m.output_index("vocm_y")];
}

// impulse-momentum from touchdown to take-off at every sample, with the ground impulse the driver
// integrates (a quadrature of the applied ground force, so impacts between samples count):
// Delta v_CoM = J / m, minus g t vertically, to 2e-3 m/s
void expect_momentum_balance(const Model& m, const DropJumpSetup& s, const ModelState& st, const DropJumpResult& r) {
  const double mass = total_mass(m, s, st), g = std::fabs(s.p[m.parameter_index("g")]);
  const std::size_t it = col(r, "time_s"), ivy = col(r, "com_vy_m_s"), ivx = col(r, "com_vx_m_s"),
                    ijy = col(r, "impulse_y_Ns"), ijz = col(r, "impulse_z_Ns");
  for (const auto& row : r.rows) {
    EXPECT_NEAR(row[ivy] - r.rows[0][ivy], row[ijz] / mass - g * row[it], 2e-3) << "t = " << row[it];
    EXPECT_NEAR(row[ivx] - r.rows[0][ivx], row[ijy] / mass, 2e-3) << "t = " << row[it];
  }
}

// the thesis run obeys contact and momentum physics: ground force only with a point below ground, and
// the CoM velocity change equals the ground impulse over the mass minus g t (Newton, both directions)
TEST(DropJump, ThesisRunObeysContactAndMomentum) {
  const ThesisRun& run = thesis_run();
  const Model& m = run.m;
  const DropJumpSetup& s = run.s;
  const ModelState& st = run.st;
  const DropJumpResult& r = run.r;
  ASSERT_TRUE(r.taken_off);
  EXPECT_NEAR(total_mass(m, s, st), 88.6, 1.5);  // the subject (§3.3: 88.6 kg) with shoes
  const std::size_t it = col(r, "time_s"), ifz = col(r, "grf_z_N"), ify = col(r, "grf_y_N"),
                    ic = col(r, "compression_toe_m");
  for (const auto& row : r.rows)
    if (row[ic] == 0 && row[ic + 1] == 0 && row[ic + 2] == 0) {
      EXPECT_EQ(row[ifz], 0.0) << "vertical ground force without contact at t = " << row[it];
      EXPECT_EQ(row[ify], 0.0) << "horizontal ground force without contact at t = " << row[it];
    }
  expect_momentum_balance(m, s, st, r);
}

// the Schur-complement Newton solver (cvode_session.cpp) against CVODE's own dense LU: the same
// first 60 ms of the thesis run (impact included) to well inside the integration tolerance
TEST(DropJump, SecondOrderSolverMatchesDenseLu) {
  Model m(kanegen_model_drop_jump_compliant());
  DropJumpSetup s = thesis_setup(m);
  const ModelState st = thesis_state(m, s, 0.0);
  DropJumpOptions a, b;
  a.t_end = b.t_end = 0.06;
  b.second_order_solver = false;
  const DropJumpResult ra = simulate_drop_jump(m, s, st, a), rb = simulate_drop_jump(m, s, st, b);
  ASSERT_EQ(ra.rows.size(), rb.rows.size());
  const std::size_t ivy = col(ra, "com_vy_m_s"), ifz = col(ra, "grf_z_N"), ik = col(ra, "knee_rad");
  for (std::size_t k = 0; k < ra.rows.size(); ++k) {
    EXPECT_NEAR(ra.rows[k][ivy], rb.rows[k][ivy], 1e-4) << "t = " << ra.rows[k][0];
    EXPECT_NEAR(ra.rows[k][ik], rb.rows[k][ik], 1e-4) << "t = " << ra.rows[k][0];
    EXPECT_NEAR(ra.rows[k][ifz], rb.rows[k][ifz], 1e-3 * (100 + std::abs(rb.rows[k][ifz]))) << "t = " << ra.rows[k][0];
  }
}

// the 1 N C1 ramp clamp of the data file against the exact clamp with its switching events (a second
// formulation of the same contact): the pin thesis run, whose toe slides along the clamp late in
// contact, agrees in take-off, jump height and the CoM velocity at every sample
TEST(DropJump, SmoothClampMatchesExactClampWithEvents) {
  const Model m(kanegen_model_drop_jump_pin());
  DropJumpSetup smooth = thesis_setup(m);
  ASSERT_EQ(smooth.contact.options.clamp_smoothing_N, 1.0);  // models/drop_jump/data/ground_contact.toml
  DropJumpSetup exact = smooth;
  exact.contact.options.clamp_smoothing_N = 0.0;
  const ModelState st = thesis_state(m, smooth, 0.0);
  const DropJumpResult rs = simulate_drop_jump(m, smooth, st), re = simulate_drop_jump(m, exact, st);
  ASSERT_TRUE(rs.taken_off);
  ASSERT_TRUE(re.taken_off);
  EXPECT_NEAR(rs.contact_time_s, re.contact_time_s, 1e-3);
  EXPECT_NEAR(rs.jump_height_m, re.jump_height_m, 1e-3);
  const std::size_t ivy = col(rs, "com_vy_m_s"), ifz = col(rs, "grf_z_N");
  const std::size_t n = std::min(rs.rows.size(), re.rows.size()) - 1;  // the take-off rows may differ in time
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(rs.rows[k][ivy], re.rows[k][ivy], 1e-3) << "t = " << rs.rows[k][0];
    EXPECT_NEAR(rs.rows[k][ifz], re.rows[k][ifz], 5 + 1e-3 * std::abs(re.rows[k][ifz])) << "t = " << rs.rows[k][0];
  }
  EXPECT_GT(re.events, rs.events);  // the exact clamp's switching points are events
}

// the same model and touchdown state with the activations the jump-height optimiser found
// (examples/thesis/activations_max_jump.toml): the model can jump. It lands heel and all, leaves
// the ground moving up, and keeps the momentum balance (ground impulse only) to take-off.
TEST(DropJump, OptimisedActivationsJump) {
  const Model m(kanegen_model_drop_jump_compliant());
  DropJumpSetup s = thesis_setup(m);
  s.activations = biomech::load_activations(kExamples + "/activations_max_jump.toml", s.generators);
  const ModelState st = thesis_state(m, s, 0.0);
  const DropJumpResult r = simulate_drop_jump(m, s, st);
  ASSERT_TRUE(r.taken_off);
  EXPECT_GT(r.contact_time_s, 0.2);
  EXPECT_GT(r.takeoff_com_vy, 1.0);
  EXPECT_GT(r.jump_height_m, 0.3);
  EXPECT_GT(r.max_compression_m[2], 0.0);  // the heel lands
  expect_momentum_balance(m, s, st, r);
}

// what the thesis run should show and does not (docs/simulation.md, "Why the thesis run does not
// jump"): the model leaves the ground moving up. Disabled: the Appendix 5 activations, fitted with
// the subject's touchdown state, collapse from the estimated one (no posture of the scan jumps),
// while optimised activations jump (OptimisedActivationsJump above).
TEST(DropJump, DISABLED_ThesisRunTakesOffMovingUp) {
  const DropJumpResult& r = thesis_run().r;
  ASSERT_TRUE(r.taken_off);
  EXPECT_GT(r.takeoff_com_vy, 0.0);
  EXPECT_GT(r.jump_height_m, 0.0);
}

}  // namespace
}  // namespace kanegen::simulate
