// kanegen simulate: a scenario resolved against a model, and its simulation.
//
// resolve_simulation() turns a ScenarioFile (scenario_file.h, docs/scenario-format.md) into a
// Simulation: every name looked up once in the model, the contact elements, actuators, passive
// elements, initial state, events, time-series columns and summary metrics held as index tables.
// The right-hand side and the event handling loop over those tables (as MuJoCo's forward pass
// loops over its actuators); no model's names appear in this code.
//
// State y = [q (nq); u (nu); theta_cc (nact, SEC formulation only); J (2, the ground impulse)].
// The right-hand side per call:
//   1. contact elements: position and velocity outputs (an output group holding them, when the
//      model has one) -> the contact law with the element's anchor -> its force inputs;
//   2. activation (t) -> actuator torques (direct or SEC) -> generalised torques on the joints;
//      passive elements add theirs -> the joints' torque inputs;
//   3. forward dynamics -> q', u'; theta_cc' from the SEC; J' = the summed contact forces.
// Events: CVODE roots on each element's height (touchdown, lift-off), t - t_min, and each
// element's unclamped vertical force (exact clamp only); the anchors change only at events.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kanegen/biomech/activation.h"
#include "kanegen/biomech/contact.h"
#include "kanegen/biomech/generators.h"
#include "kanegen/biomech/passive.h"
#include "kanegen/dynamics.h"
#include "kanegen/model.h"
#include "kanegen/simulate/scenario_file.h"

namespace kanegen::simulate {

// a joint of the scenario: a model coordinate, its speed, the input its torque drives, and the
// anatomical angle = sign * q + offset (rad) that postures and passive laws are written in
struct JointSpec {
  std::string name;
  int q = -1, u = -1;   // model coordinate and speed
  int torque = -1;      // model input of the generalised torque (-1: none)
  double sign = 1, offset = 0;
  double range_lo = -HUGE_VAL, range_hi = HUGE_VAL;  // anatomical range of motion (rad)
};

// one contact element: a model point (its position and velocity outputs) and the inputs it drives
struct ContactElement {
  std::string name;
  std::array<int, 4> outputs{};  // horizontal, vertical position; horizontal, vertical velocity
  int force_horizontal = -1, force_vertical = -1;  // model inputs
  biomech::ContactVertical vertical;
  biomech::ContactHorizontal horizontal;
};

struct GroundSpec {
  bool enabled = true;
  biomech::ContactOptions options;
  bool reanchor_each_touch = false;
  int output_group = -1;  // a model output group holding every element's outputs, or -1
};

// activation of one actuator against time
struct ActivationProfile {
  enum class Kind { quintic, constant, table } kind = Kind::constant;
  biomech::ActivationQuinticYeadonHiley2000 quintic;
  double constant = 0;
  std::vector<double> t, a;  // table: times (s, increasing) and levels, linear between, held outside
  double level(double time) const noexcept;
};

struct ActuatorSpec {
  bool enabled = true;
  bool sec = false;                 // series-elastic formulation (theta_cc states)
  biomech::GeneratorSet generators; // GeneratorAngle::joint indexes `joints`
  std::vector<ActivationProfile> activations;  // (generators)
};

struct PassiveElement {
  enum class Law { riener_edrich1999, mtp_allen2010 } law = Law::riener_edrich1999;
  std::string name;
  std::array<int, 3> joints{-1, -1, -1};  // riener_edrich1999: ankle, knee, hip; mtp_allen2010: mtp
  biomech::MtpPassiveSide side = biomech::MtpPassiveSide::inferior;
  double bilateral_factor = 1;
};

// the initial state (thesis §7.4, generalised): everything 0 (springs unstretched, at rest), then
// coordinates and speeds by name, joint angles and rates in anatomical terms, a joint solved so
// that one contact element clears another by a height, the body placed on the ground, and the
// root speeds solved for a whole-body CoM velocity
struct InitialSpec {
  Location at;                     // the [initial] table, for messages
  std::vector<std::pair<int, double>> q, u;                   // model index, value
  std::vector<std::pair<int, double>> joint_angle, joint_rate;  // joint index, anatomical rad, rad/s
  int ground_element = -1;         // the first of ground_elements, the clearances' reference (-1: no placement)
  std::vector<int> ground_elements;  // the lowest of these is placed at ground_height
  double ground_height = 0;        // m: 0 touching, > 0 a drop from that height
  int vertical_coordinate = -1;    // coordinate moving the whole body vertically
  int horizontal_element = -1, horizontal_coordinate = -1;
  double horizontal_position = 0;  // m
  struct Clearance {
    int element = -1;              // this element `height` above ground_element
    double height = 0;             // m
    int joint = -1;                // by this joint's coordinate, searched over (-pi, pi]
    bool anterior = true;          // with the element ahead of ground_element (false: behind it)
    double max_abs_angle = 0;      // rad, the joint's anatomical angle limit (0: none)
  };
  std::vector<Clearance> clearances;
  bool com_velocity = false;
  std::array<double, 2> com_target{};       // m/s, horizontal and vertical
  std::array<int, 2> com_outputs{-1, -1};    // the model's CoM velocity outputs
  std::array<int, 2> com_speeds{-1, -1};     // speeds translating the whole body
};

struct IntegratorSpec {
  double rtol = 1e-6, atol = 1e-8;
  double max_step = 0;           // s, 0: none
  long max_steps = 200000;       // per output interval
  int max_restarts = 20;
  bool second_order_solver = true;
  // the Newton matrices' Jacobian: analytic (SimulationRhs::jacobian) when the model and scenario
  // allow it, difference quotients otherwise (automatic); or either by request
  enum class Jacobian { automatic, analytic, difference_quotient } jacobian = Jacobian::automatic;
};

struct EventSpec {
  double t_end = 1.0;            // s
  // s: take-off is the first time at least this long after the first touchdown with no element in
  // contact (contact time: take-off - first touchdown)
  double takeoff_min_time = 0.2;
  bool stop_at_takeoff = true;
};

// jump height (§7.3.2): CoM height at take-off + vy^2 / 2|g| - the standing CoM height above the
// lowest contact element
struct JumpSpec {
  bool enabled = false;
  int com_height = -1, com_vertical_velocity = -1, com_horizontal_velocity = -1;  // outputs
  int gravity = -1;              // model parameter of g
  std::vector<std::pair<int, double>> standing_q;             // model index, value
  std::vector<std::pair<int, double>> standing_joint_angle;   // joint index, anatomical rad
};

// a time-series column
struct ColumnSpec {
  // a model output, a model input, a contact element's compression or slip, or a joint's
  // anatomical angle (sign q + offset, rad)
  enum class Source { output, input, compression, slip, joint } source = Source::output;
  std::string name;
  int index = -1;  // output, input, contact element or joint
};

// a summary metric
struct MetricSpec {
  enum class Kind { peak, compression, slip, max, peak_ratio_pct } kind = Kind::peak;
  std::string name;       // key in summary.json
  std::string time_name;  // peak: key of the time of the peak (may be empty)
  int output = -1;        // peak: the output; peak_ratio_pct: the reference output
  double window = 0;      // peak_ratio_pct: [0, window] s
  std::vector<std::string> keys;          // max, peak_ratio_pct: object keys
  std::vector<std::vector<int>> of;       // per key: outputs (max: the largest of them)
};

struct Simulation {
  const Model* model = nullptr;
  std::string name;                  // scenario file
  std::vector<double> p;             // model parameters (np)
  std::vector<JointSpec> joints;
  GroundSpec ground;
  std::vector<ContactElement> contacts;
  ActuatorSpec actuators;
  std::vector<PassiveElement> passive;
  InitialSpec initial;
  IntegratorSpec integrator;
  EventSpec events;
  JumpSpec jump;
  double dt_out = 1e-3;              // s
  std::vector<ColumnSpec> columns;
  bool actuator_columns = false, impulse_columns = false;
  std::vector<MetricSpec> metrics;
};

// resolve `file` against `model` (which outlives the result); throws ScenarioError "file:line:col: what"
Simulation resolve_simulation(const ScenarioFile& file, const Model& model);

// why the analytic Jacobian (SimulationRhs::jacobian) is not available for `sim` on `model`: the
// model has no generated derivatives, or the contact elements' outputs are in no output group
// that has them; empty when it is
std::string analytic_jacobian_missing(const Model& model, const Simulation& sim);

// the model file the scenario names (model.file; absolute, or relative to the working directory):
// a model file (.toml; a variant is a model file that includes its base) or an Autolev listing (.al)
struct ScenarioModel {
  std::string file;
};
ScenarioModel scenario_model(const ScenarioFile& file);

// ---------------------------------------------------------------------------------------------
struct ModelState {
  std::vector<double> q, u;  // (nq), (nu)
};
// the initial state of InitialSpec; throws ScenarioError when the posture cannot be built
ModelState initial_state(const Simulation& sim);
// the standing CoM height above the lowest contact element (m), JumpSpec's reference
double standing_com_height(const Simulation& sim);

// the right-hand side (buffers sized once); usable on its own (tests, Jacobians)
class SimulationRhs {
 public:
  explicit SimulationRhs(const Simulation& sim);
  int size() const { return n_; }
  int n_sec() const { return nsec_; }
  int impulse_index() const { return n_ - 2; }
  int n_roots() const { return 2 * static_cast<int>(sim_.contacts.size()) + 1; }
  // y (size()) -> ydot (size()); 0 ok, 1 recoverable failure. noexcept, no allocation.
  int evaluate(double t, const double* y, double* ydot) noexcept;
  // whether jacobian() is available: the model has generated derivatives and the contact elements'
  // outputs come from an output group that has them (or there are no contact elements)
  bool has_jacobian() const { return has_jacobian_; }
  // J = d ydot / d y (size() x size(), column-major) at (t, y), by the chain rule through the
  // contact law, the actuators and passive moments (biomech/derivatives.h) and the model's
  // generated derivatives, with one factorisation of M; 0 ok, 1 recoverable failure. Anchors and
  // contact states are held, as in evaluate(). noexcept, no allocation.
  int jacobian(double t, const double* y, double* J) noexcept;
  // roots: z[i] element i's height (m); z[n] = t - the earliest take-off; z[n + 1 + i] element i's unclamped
  // vertical force (kN) below ground with the exact clamp on, else 1
  void roots(double t, const double* y, double* z) noexcept;
  void set_clamp_event(int i, bool on) noexcept { clamp_on_[i] = on; }
  // t_min of the take-off root z[n] = t - t_min: the first touchdown + EventSpec::takeoff_min_time
  void set_takeoff_earliest(double t) noexcept { takeoff_earliest_ = t; }
  // element states at y
  void points(double t, const double* y, std::vector<biomech::PointState>& s) noexcept;
  const std::vector<double>& inputs() const { return r_; }  // (nr) of the last evaluate()
  const Data& data() const { return data_; }
  std::vector<biomech::ContactAnchor>& anchors() { return anchors_; }
  const std::vector<double>& activation() const { return act_; }
  const std::vector<double>& actuator_torques() const { return torque_; }
  void init_sec(double t, double* y) noexcept;  // theta_cc at (t, q, u) into y[nq + nu ...]

 private:
  void contact_forces(double t, const double* y) noexcept;
  void joint_torques(double t, const double* y) noexcept;
  void contact_input_derivatives(double t, const double* y) noexcept;
  void joint_input_derivatives(const double* y) noexcept;
  void passive_derivatives() noexcept;
  void allocate_jacobian();
  void fill_jacobian(double* J) const noexcept;
  const Simulation& sim_;
  const Model& model_;
  Data data_;
  int nq_, nu_, n_, nsec_;
  std::vector<double> r_, out_, zeros_, act_, torque_, cc_rate_, jq_, ju_, tau_;
  std::vector<biomech::PointState> ps_;
  std::vector<std::array<int, 4>> pt_;  // element i's outputs: indices into out_
  std::vector<biomech::ContactAnchor> anchors_;
  std::vector<char> clamp_on_;
  const kanegen_output_group* group_ = nullptr;
  double takeoff_earliest_ = 0;
  // jacobian() buffers: the inputs' derivatives by q, u, theta_cc; the output group's; the joint
  // torques' and SEC rates'; du'/d(q, u, theta_cc) after the solve
  bool has_jacobian_ = false;
  RowMatrix dr_dq_, dr_du_, dr_dcc_;            // (nr x nq), (nr x nu), (nr x nsec)
  RowMatrix group_dq_, group_du_;               // (group outputs x nq), (x nu)
  RowMatrix dtau_dq_, dtau_du_, dtau_dcc_;      // (joints x joints), (joints x nsec)
  RowMatrix drate_dq_, drate_du_;               // (nsec x joints)
  std::vector<double> drate_dcc_;               // (nsec)
  Eigen::MatrixXd dudot_dq_, dudot_du_, dudot_dcc_;  // (nu x nq), (nu x nu), (nu x nsec)
  std::vector<double> ydot_;                    // (size())
};

// ---------------------------------------------------------------------------------------------
struct SimulationResult {
  bool taken_off = false;
  double contact_time_s = 0;         // take-off - first touchdown (s)
  double t_final = 0;
  double takeoff_com_height_m = 0, takeoff_com_vx = 0, takeoff_com_vy = 0;
  double standing_com_height_m = 0;
  double jump_height_m = 0;          // without take-off: the CoM height at the end above standing
  double first_touchdown_s = std::numeric_limits<double>::quiet_NaN();
  double flight_time_before_min_s = 0;
  int flights_before_min = 0;
  // metrics, in the scenario's order: a number, or an object of named numbers
  struct Metric {
    std::string name;
    std::vector<std::string> keys;   // empty: a plain number
    std::vector<double> values;      // (1) or (keys)
  };
  std::vector<Metric> metrics;
  long rhs_evaluations = 0, steps = 0, events = 0, jacobians = 0, newton_iterations = 0;
  long error_test_failures = 0, clamp_events_suspended = 0, solver_restarts = 0;
  double wall_time_s = 0;
  std::vector<std::string> columns;  // time series: every dt_out and the take-off instant
  std::vector<std::vector<double>> rows;
  const Metric* metric(const std::string& name) const;  // or null
};

// CVODE failed during a simulation at time t (s); columns and rows: the time series up to there
class SimulationFailure : public std::runtime_error {
 public:
  SimulationFailure(const std::string& what, double t, std::vector<std::string> columns = {},
                    std::vector<std::vector<double>> rows = {})
      : std::runtime_error(what), t_(t), columns_(std::move(columns)), rows_(std::move(rows)) {}
  double t() const { return t_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }

 private:
  double t_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

// simulate from `initial`; throws SimulationFailure when CVODE fails
SimulationResult simulate(const Simulation& sim, const ModelState& initial);

// summary.json (numbers to 17 significant digits; contact time and jump height null without
// take-off) and the time series as CSV; both written atomically
std::string summary_json(const SimulationResult& r);
void write_timeseries(const SimulationResult& r, const std::string& path);
void write_summary(const SimulationResult& r, const std::string& path);

}  // namespace kanegen::simulate
