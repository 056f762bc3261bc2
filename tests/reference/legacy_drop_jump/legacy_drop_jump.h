// The reference drop-jump driver: the thesis drop jump (McErlain-Naylor 2017, §7.4, §7.5.4) written
// for the thesis model's names (toe/MTP/heel p1/p3/p5, the torque inputs rmtptq .. relbtq, q22..q27),
// with its own CVODE loop. The scenario simulation (kanegen::simulate) must reproduce it: the
// regression test and the bench compare the two. Its setup is built from a resolved scenario, so the
// data live once, in the scenario files.
//
// State y = [q (nq); u (nu); theta_cc (n_gen, SEC formulation only)]. The right-hand side, per call:
//   1. toe p1, MTP p3, heel p5 positions and velocities from the model's position/velocity outputs
//      (model.abi().outputs with u' = 0: those outputs do not depend on u');
//   2. ground forces per point from biomech::ground_contact_mcerlain_naylor2017 with the current
//      anchors (anchors change only between CVODE segments, never inside the RHS);
//   3. activation (t) -> generator torques (SEC or direct) + Riener & Edrich passive torques -> the
//      joint-torque inputs rmtptq .. relbtq;
//   4. forward_dynamics -> q', u'; theta_cc' from the SEC.
// It never allocates or throws: 0 ok, 1 recoverable (singular M, non-finite value), -1 never used.
//
// Events: CVODE root finding on the three point heights (and on t - t_min) stops the integration
// exactly at every touchdown / lift-off of each point; the anchor is set there and CVODE is
// reinitialised (CVodeReInit). Take-off: the first time >= t_min (0.2 s) when toe, MTP and heel are
// all above ground; flights before t_min continue and are counted (TakeoffTracker).
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "kanegen/biomech/activation.h"
#include "kanegen/biomech/contact.h"
#include "kanegen/simulate/simulation.h"
#include "kanegen/simulate/takeoff.h"
#include "kanegen/biomech/generators.h"
#include "kanegen/biomech/passive.h"
#include "kanegen/biomech/series_elastic.h"
#include "kanegen/dynamics.h"
#include "kanegen/model.h"

namespace kanegen::legacy {

using simulate::TakeoffTracker;

constexpr int kToe = 0, kMtp = 1, kHeel = 2;  // contact point order (p1, p3, p5)

// ---------------------------------------------------------------------------------------------
// touchdown posture
struct TouchdownPosture {
  double orientation = 0;            // q3: lower trunk from the horizontal (rad)
  double orientation_rate = 0;       // u3 (rad/s)
  double com_vx = 0, com_vy = 0;     // whole-body CoM velocity (m/s)
  // anatomical joint angles (deg): Riener & Edrich conventions for hip/knee/ankle
  double hip_flexion_deg = 0, knee_flexion_deg = 0, ankle_plantar_flexion_deg = 0;
  double shoulder_flexion_deg = 0, elbow_flexion_deg = 0;
  double toe_clearance_m = 0;        // toe height above the MTP (m): sets the MTP angle (MTP first contact)
  // finite: q_ankle = plantar flexion - ankle_offset_rad (the scenario's arithmetic) instead of
  // plantar flexion - pi/2 + thetarfoot
  double ankle_offset_rad = std::numeric_limits<double>::quiet_NaN();
  // joint angular velocities in the same anatomical senses (deg/s)
  double hip_flexion_rate_deg_s = 0, knee_flexion_rate_deg_s = 0, ankle_plantar_flexion_rate_deg_s = 0;
  double shoulder_flexion_rate_deg_s = 0, elbow_flexion_rate_deg_s = 0, mtp_rate_deg_s = 0;
};
// the posture of a drop-jump scenario's [initial] table (the thesis scenario's names)
TouchdownPosture touchdown_of(const simulate::ScenarioFile& scenario, const simulate::Simulation& sim,
                              bool scenario_arithmetic);

// the model state at touchdown (§7.4): joint angles and rates from the posture, springs unstretched
// with zero rate, toe at x = 0 and the MTP at height 0, toe/point velocities such that the CoM
// velocity equals (com_vx, com_vy). Works for every drop-jump variant (coordinates looked up by name).
using simulate::ModelState;
ModelState touchdown_state(const Model& model, const std::vector<double>& p, const TouchdownPosture& posture);

// CoM height (m) of the standing posture (lower trunk vertical, sole flat on the ground at
// thetarfoot, arms hanging): the reference of the thesis' jump height (§7.3.2)
double standing_com_height(const Model& model, const std::vector<double>& p);

// ---------------------------------------------------------------------------------------------
struct DropJumpOptions {
  bool torques = true;        // torque generators on (activation profiles)
  // series-elastic formulation (15 theta_cc states). Default false: the direct formulation, which is
  // what §5.4.8 assumes ("the contractile component velocity was equal to the joint angular
  // velocity"); with SEC the thesis run still fails in CVODE during the collapse (0.199 s), see
  // docs/simulation.md.
  bool sec = false;
  bool passive = true;        // Riener & Edrich / Allen passive torques
  bool contact = true;        // ground contact forces
  double rtol = 1e-6, atol = 1e-8;  // CVODE BDF tolerances (atol applies to every state)
  double max_step = 0;        // 0: no limit (s)
  int max_restarts = 20;      // CVODE restarts allowed after repeated error-test/convergence failures
  bool second_order_solver = true;  // Newton systems through the q' = u Schur complement (cvode_session.h)
  double dt_out = 1e-3;       // output interval (s)
  double t_end = 1.0;         // hard stop (s) when no take-off
  double takeoff_min_time = 0.2;  // §7.4
  bool stop_at_takeoff = true;
  double accel_window = 0.05; // peak accelerations over [0, accel_window] (Fig 7.40: first 50 ms)
};

// the thesis' passive moments on the model's joint coordinates q22..q25 in that order
struct PassiveTorqueRienerEdrich1999 {
  double ankle_neutral_rad = 0, mtp_flat_rad = 0;  // pi/2 + thetarfoot, -thetarfoot
  // finite: plantar flexion = q_ankle + ankle_offset_rad (the scenario's arithmetic) instead of
  // pi + q_ankle - ankle_neutral_rad (the same angle, rounded differently)
  double ankle_offset_rad = std::numeric_limits<double>::quiet_NaN();
  biomech::MtpPassiveSide mtp_side = biomech::MtpPassiveSide::inferior;
  bool include_mtp = true;
  double bilateral_factor = 1.0;
  void add_joint_torques(const double* q, double* tau) const noexcept;  // q, tau (6)
};

struct FootContactParams {
  biomech::ContactVertical toe_mtp, heel;
  biomech::ContactHorizontal horizontal;
  biomech::ContactOptions options;
  bool reanchor_each_touch = false;
};

struct ActivationSet {
  std::vector<biomech::ActivationQuinticYeadonHiley2000> profiles;  // (n)
};

struct DropJumpSetup {
  biomech::GeneratorSet generators;
  ActivationSet activations;
  FootContactParams contact;
  PassiveTorqueRienerEdrich1999 passive;
  std::vector<double> p;      // model parameters (np)
};

// the right-hand side object (buffers sized once). Usable on its own (tests, Jacobians).
class DropJumpRhs {
 public:
  DropJumpRhs(const Model& model, const DropJumpSetup& setup, const DropJumpOptions& options);
  int size() const { return n_; }        // nq + nu (+ n_gen with SEC) + 2 (ground impulse y, z)
  int impulse_index() const { return n_ - 2; }  // J = integral of the ground force (N s), in the state
  int n_sec() const { return nsec_; }
  // y (size()) -> ydot (size()); 0 ok, 1 recoverable failure. noexcept, no allocation.
  int evaluate(double t, const double* y, double* ydot) noexcept;
  // event functions at y: z[0..2] heights of toe, MTP, heel (m); z[3] = t - t_min; z[4..6] the
  // unclamped vertical contact forces (kN) where a point is below ground, else 1. noexcept.
  void point_heights(double t, const double* y, double* z) noexcept;
  // switch point i's clamp event z[4 + i] off (it then reads 1) or back on
  void set_clamp_event(int i, bool on) noexcept { clamp_root_on_[i] = on; }
  // point states at y (positions/velocities from the outputs)
  void points(double t, const double* y, std::array<biomech::PointState, 3>& s) noexcept;
  // inputs r (nr) computed by the last evaluate()
  const std::vector<double>& inputs() const { return r_; }
  const Data& data() const { return data_; }
  std::array<biomech::ContactAnchor, 3>& anchors() { return anchors_; }
  const std::vector<double>& activation() const { return act_; }
  const std::vector<double>& generator_torques() const { return gen_torque_; }
  // initial theta_cc (SEC) at (t, q, u) written into y[nq+nu ...]
  void init_sec(double t, double* y) noexcept;
  long evaluations() const { return evaluations_; }

 private:
  // ground-contact forces of toe, MTP and heel at y, into the inputs r_
  void contact_forces(double t, const double* y) noexcept;
  const Model& model_;
  const DropJumpSetup& setup_;
  DropJumpOptions opt_;
  Data data_;
  int nq_, nu_, n_, nsec_;
  std::vector<double> r_, y_out_, zeros_, act_, gen_torque_, cc_rate_, group_out_;
  const kanegen_output_group* contact_group_ = nullptr;  // the model's "contact" output group, if any
  std::array<double, 6> jq_{}, ju_{}, tau_{};
  std::array<int, 6> iq_{}, iu_{}, itau_{};
  std::array<int, 3> iry_{}, irz_{};
  std::array<std::array<int, 4>, 3> pt_{};  // point i's y, z, ydot, zdot: index into the outputs or the group
  std::array<biomech::ContactAnchor, 3> anchors_{};
  std::array<bool, 3> clamp_root_on_{true, true, true};
  long evaluations_ = 0;
};

// ---------------------------------------------------------------------------------------------
struct DropJumpResult {
  bool taken_off = false;
  double contact_time_s = 0;          // take-off time (touchdown at t = 0)
  double t_final = 0;
  double takeoff_com_height_m = 0, takeoff_com_vx = 0, takeoff_com_vy = 0;
  double standing_com_height_m = 0;
  double jump_height_m = 0;           // CoM peak (take-off height + vy^2 / 2|g|) - standing CoM height
  double peak_grf_vertical_N = 0, time_of_peak_grf_s = 0;
  std::array<double, 3> max_compression_m{}, max_horizontal_slip_m{};
  bool has_compliant_joints = false;  // ankle, knee, hip, mid-trunk, shoulder deformations present
  // ankle, knee, hip, mid_trunk, shoulder, shank_wobble, thigh_wobble, trunk_wobble (m)
  std::array<double, 8> max_deformation_m{};
  // distal_shank, proximal_shank, distal_thigh, l5, c7 peak resultant acceleration, % of the MTP's
  std::array<double, 5> peak_acceleration_pct_of_mtp{};
  double flight_time_before_min_s = 0;
  int flights_before_min = 0;
  long rhs_evaluations = 0, steps = 0, events = 0;
  // solver work (summed over the restarts at events): Jacobians, Newton iterations, error-test failures
  long jacobians = 0, newton_iterations = 0, error_test_failures = 0;
  long clamp_events_suspended = 0;  // chattering clamp events switched off (drop_jump.cpp)
  long solver_restarts = 0;  // restarts after repeated CVODE failures (DropJumpOptions::max_restarts)
  double wall_time_s = 0;
  double first_touchdown_s = 0;       // first time a point was in contact (0 for the thesis start)
  std::vector<std::string> columns;   // time series (every dt_out, plus the take-off instant)
  std::vector<std::vector<double>> rows;
};

// simulate from `initial` (q, u at t = 0). Throws std::runtime_error when CVODE fails.
DropJumpResult simulate_drop_jump(const Model& model, const DropJumpSetup& setup, const ModelState& initial,
                                  const DropJumpOptions& options = {});

// the setup of a resolved thesis scenario (its joints in the order mtp, ankle, knee, hip, shoulder,
// elbow; its contact elements toe, mtp, heel; quintic activations), with the options it implies
// scenario_arithmetic: the ankle convention computed as the scenario does (its joint offset), so
// that both drivers do the same floating-point operations
DropJumpSetup setup_of(const simulate::Simulation& sim, bool scenario_arithmetic);
DropJumpOptions options_of(const simulate::Simulation& sim);

}  // namespace kanegen::legacy
