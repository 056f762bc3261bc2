// kanegen simulate: one simulation of a resolved scenario through the CVODE event loop: contact
// events and anchors, clamp events, take-off, time series and summary metrics.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "kanegen/cvode_session.h"
#include "kanegen/event_loop.h"
#include "kanegen/simulate/simulation.h"
#include "kanegen/simulate/takeoff.h"

namespace kanegen::simulate {
namespace {

struct CvodeUser {
  SimulationRhs* rhs;
  long calls = 0;
};

int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<CvodeUser*>(user);
  ++c->calls;
  return c->rhs->evaluate(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

int cv_jacobian(double t, const double* y, double* J, void* user) {
  return static_cast<CvodeUser*>(user)->rhs->jacobian(t, y, J);
}

int cv_root(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  static_cast<CvodeUser*>(user)->rhs->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}

// the time-series header of a scenario
std::vector<std::string> column_names(const Simulation& s) {
  std::vector<std::string> names{"time_s"};
  for (const ColumnSpec& c : s.columns) names.push_back(c.name);
  if (s.actuator_columns)
    for (const auto& g : s.actuators.generators.generators) {
      names.push_back("gen_" + g.name + "_Nm");
      names.push_back("act_" + g.name);
    }
  if (s.impulse_columns) {
    names.push_back("impulse_y_Ns");  // integral of the horizontal contact forces from t = 0
    names.push_back("impulse_z_Ns");
  }
  return names;
}

// the event handler: contact state, anchors, clamp-event guard, take-off, samples and metrics
class Run : public EventHandler {
 public:
  Run(const Simulation& s, SimulationRhs& rhs, double* y, SimulationResult& res)
      : s_(s), m_(*s.model), rhs_(rhs), y_(y), res_(res), nc_(s.contacts.size()), ps_(nc_), contact_(nc_, 0),
        burst_(nc_, 0), burst_last_(nc_, -1.0), ydot_(rhs.size()), yo_(m_.ny()) {
    res_.columns = column_names(s);
    row_.resize(res_.columns.size());
    for (const MetricSpec& mt : s.metrics) {
      SimulationResult::Metric r{mt.name, mt.keys, std::vector<double>(std::max<std::size_t>(1, mt.keys.size()), 0.0)};
      res_.metrics.push_back(r);
      if (mt.kind == MetricSpec::Kind::peak) {
        res_.metrics.back().values[0] = -HUGE_VAL;
        peak_time_.push_back(0.0);
      } else {
        peak_time_.push_back(0.0);
      }
      ratio_peaks_.emplace_back(mt.kind == MetricSpec::Kind::peak_ratio_pct ? mt.keys.size() + 1 : 0, 0.0);
    }
  }

  // contact at t0: below ground, or on it moving down; anchored there
  void start(double t0) {
    rhs_.points(t0, y_, ps_);
    rhs_.set_takeoff_earliest(s_.events.t_end + 1.0);  // no take-off root before the first touchdown
    for (std::size_t i = 0; i < nc_; ++i) {
      contact_[i] = ps_[i].z < 0 || (ps_[i].z <= 1e-12 && ps_[i].zdot < 0);
      if (contact_[i]) {
        rhs_.anchors()[i] = {true, ps_[i].y};
        first_touchdown(t0);
      }
    }
    observe(t0, true);
  }

  bool on_root(double t, const int* found) override {
    rhs_.points(t, y_, ps_);
    // the clamp of an element's vertical force can chatter: where the damper would pull, the force
    // slides along zero and every step crosses it. After kClampBurst clamp events of one element,
    // each within kClampBurstWindow of the one before, its clamp event is switched off (CVODE steps
    // over the kink) until its next touchdown or lift-off.
    for (std::size_t i = 0; i < nc_; ++i) {
      if (found[nc_ + 1 + i] != 0) {
        burst_[i] = t - burst_last_[i] < kClampBurstWindow ? burst_[i] + 1 : 1;
        burst_last_[i] = t;
        if (burst_[i] >= kClampBurst) {
          rhs_.set_clamp_event(static_cast<int>(i), false);
          ++res_.clamp_events_suspended;
        }
      }
      // height through 0: decreasing is a touchdown, increasing a lift-off
      if (found[i] != 0) set_contact(i, found[i] < 0, t);
    }
    observe(t, false);
    if (takeoff_now(t) && s_.events.stop_at_takeoff) {
      observe(t, true);
      return true;
    }
    return false;
  }

  void on_failure(double t, int) override { failed_at_ = t; }
  double failed_at() const { return failed_at_; }

  bool on_output(double t) override {
    // refresh the contact state where a root was missed (|z| clear of 0)
    rhs_.points(t, y_, ps_);
    for (std::size_t i = 0; i < nc_; ++i) {
      if (ps_[i].z < -1e-9 && !contact_[i]) set_contact(i, true, t);
      else if (ps_[i].z > 1e-9 && contact_[i]) set_contact(i, false, t);
    }
    observe(t, true);
    return takeoff_now(t) && s_.events.stop_at_takeoff;
  }

  void finish() {
    // no take-off: the jump height is the CoM's height at the end above the standing one (no
    // flight), so that a match still grades it
    if (!res_.taken_off && s_.jump.enabled)
      res_.jump_height_m = yo_[s_.jump.com_height] - res_.standing_com_height_m;
    res_.flight_time_before_min_s = tracker_.flight_time_before_min();
    res_.flights_before_min = tracker_.flights_before_min();
    for (std::size_t k = 0; k < s_.metrics.size(); ++k) {
      const MetricSpec& mt = s_.metrics[k];
      if (mt.kind == MetricSpec::Kind::peak_ratio_pct) {
        const std::vector<double>& pk = ratio_peaks_[k];
        for (std::size_t j = 0; j < mt.keys.size(); ++j)
          res_.metrics[k].values[j] = pk[0] > 0 ? 100 * pk[j + 1] / pk[0] : 0;
      }
    }
  }
  const std::vector<double>& peak_times() const { return peak_time_; }

 private:
  static constexpr int kClampBurst = 4;
  static constexpr double kClampBurstWindow = 1e-4;  // s

  bool any_contact() const { return std::any_of(contact_.begin(), contact_.end(), [](char c) { return c != 0; }); }

  // the first touchdown starts the contact phase: take-off is looked for from t_min after it
  void first_touchdown(double t) {
    if (std::isfinite(res_.first_touchdown_s)) return;
    res_.first_touchdown_s = t;
    tracker_ = TakeoffTracker(t + s_.events.takeoff_min_time);
    tracker_.start(t, true);
    rhs_.set_takeoff_earliest(t + s_.events.takeoff_min_time);
  }

  // take-off at t (after the first touchdown, the rule of TakeoffTracker): recorded the first time
  bool takeoff_now(double t) {
    if (res_.taken_off || !std::isfinite(res_.first_touchdown_s) || !tracker_.update(t, any_contact())) return false;
    takeoff(t);
    return true;
  }

  // element i touched down (on) or lifted off at t: its flag, its anchor (the first touch holds
  // unless reanchor_each_touch) and its clamp event
  void set_contact(std::size_t i, bool on, double t) {
    contact_[i] = on;
    if (on) {
      auto& a = rhs_.anchors()[i];
      if (!a.touched || s_.ground.reanchor_each_touch) a = {true, ps_[i].y};
      first_touchdown(t);
    }
    rhs_.set_clamp_event(static_cast<int>(i), true);
    burst_[i] = 0;
  }

  void update_metrics(double t) {
    for (std::size_t k = 0; k < s_.metrics.size(); ++k) {
      const MetricSpec& mt = s_.metrics[k];
      std::vector<double>& v = res_.metrics[k].values;
      switch (mt.kind) {
        case MetricSpec::Kind::peak:
          if (yo_[mt.output] > v[0]) {
            v[0] = yo_[mt.output];
            peak_time_[k] = t;
          }
          break;
        case MetricSpec::Kind::compression:
          for (std::size_t i = 0; i < nc_; ++i) v[i] = std::max(v[i], -ps_[i].z);
          break;
        case MetricSpec::Kind::slip:
          for (std::size_t i = 0; i < nc_; ++i) v[i] = std::max(v[i], std::fabs(slip_[i]));
          break;
        case MetricSpec::Kind::max:
          for (std::size_t j = 0; j < mt.keys.size(); ++j) {
            double x = -HUGE_VAL;
            for (int o : mt.of[j]) x = std::max(x, yo_[o]);
            if (std::isfinite(x)) v[j] = std::max(v[j], x);
          }
          break;
        case MetricSpec::Kind::peak_ratio_pct:
          if (t - res_.first_touchdown_s <= mt.window + 1e-12) {  // from the first touchdown
            std::vector<double>& pk = ratio_peaks_[k];
            pk[0] = std::max(pk[0], yo_[mt.output]);
            for (std::size_t j = 0; j < mt.keys.size(); ++j) pk[j + 1] = std::max(pk[j + 1], yo_[mt.of[j][0]]);
          }
          break;
      }
    }
  }

  // metrics (and a time-series row when `write`) at an accepted state
  void observe(double t, bool write) {
    rhs_.evaluate(t, y_, ydot_.data());  // inputs and u' at this state
    const int nq = m_.nq();
    m_.abi().outputs(t, y_, y_ + nq, rhs_.data().udot.data(), rhs_.inputs().data(), s_.p.data(), yo_.data());
    rhs_.points(t, y_, ps_);
    slip_.assign(nc_, 0.0);
    for (std::size_t i = 0; i < nc_; ++i)
      if (rhs_.anchors()[i].touched && ps_[i].z < 0) slip_[i] = ps_[i].y - rhs_.anchors()[i].y0;
    update_metrics(t);
    if (write) record(t);
  }

  void record(double t) {
    std::size_t c = 0;
    row_[c++] = t;
    for (const ColumnSpec& col : s_.columns) {
      switch (col.source) {
        case ColumnSpec::Source::output: row_[c++] = yo_[col.index]; break;
        case ColumnSpec::Source::input: row_[c++] = rhs_.inputs()[col.index]; break;
        case ColumnSpec::Source::compression: row_[c++] = std::max(0.0, -ps_[col.index].z); break;
        case ColumnSpec::Source::slip: row_[c++] = slip_[col.index]; break;
        case ColumnSpec::Source::joint: {
          const JointSpec& j = s_.joints[col.index];
          row_[c++] = j.sign * y_[j.q] + j.offset;
          break;
        }
      }
    }
    if (s_.actuator_columns)
      for (std::size_t g = 0; g < s_.actuators.generators.generators.size(); ++g) {
        row_[c++] = s_.actuators.enabled ? rhs_.actuator_torques()[g] : 0.0;
        row_[c++] = s_.actuators.enabled ? rhs_.activation()[g] : 0.0;
      }
    if (s_.impulse_columns) {
      row_[c++] = y_[rhs_.impulse_index()];
      row_[c++] = y_[rhs_.impulse_index() + 1];
    }
    res_.rows.push_back(row_);
  }

  void takeoff(double t) {
    rhs_.evaluate(t, y_, ydot_.data());
    m_.abi().outputs(t, y_, y_ + m_.nq(), rhs_.data().udot.data(), rhs_.inputs().data(), s_.p.data(), yo_.data());
    res_.taken_off = true;
    res_.contact_time_s = t - res_.first_touchdown_s;
    if (!s_.jump.enabled) {
      res_.jump_height_m = res_.takeoff_com_height_m = res_.takeoff_com_vx = res_.takeoff_com_vy =
          std::numeric_limits<double>::quiet_NaN();
      return;
    }
    const double gabs = std::fabs(s_.p[s_.jump.gravity]);
    res_.takeoff_com_height_m = yo_[s_.jump.com_height];
    res_.takeoff_com_vx = yo_[s_.jump.com_horizontal_velocity];
    res_.takeoff_com_vy = yo_[s_.jump.com_vertical_velocity];
    const double vy = res_.takeoff_com_vy;
    res_.jump_height_m = res_.takeoff_com_height_m + (vy > 0 ? vy * vy / (2 * gabs) : 0.0) - res_.standing_com_height_m;
  }

  const Simulation& s_;
  const Model& m_;
  SimulationRhs& rhs_;
  double* y_;
  SimulationResult& res_;
  std::size_t nc_;
  std::vector<biomech::PointState> ps_;
  std::vector<char> contact_;
  std::vector<int> burst_;
  std::vector<double> burst_last_, ydot_, yo_, row_, slip_, peak_time_;
  std::vector<std::vector<double>> ratio_peaks_;
  TakeoffTracker tracker_{0.0};
  double failed_at_ = 0;
};

}  // namespace

SimulationResult simulate(const Simulation& sim, const ModelState& initial) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Model& model = *sim.model;
  if (initial.q.size() != static_cast<size_t>(model.nq()) || initial.u.size() != static_cast<size_t>(model.nu()))
    throw std::invalid_argument("simulate: wrong initial state size");
  SimulationRhs rhs(sim);
  CvodeUser user{&rhs};
  const int nq = model.nq();
  const IntegratorSpec& is = sim.integrator;

  CvodeSession s(rhs.size());
  double* y = s.y();
  std::copy(initial.q.begin(), initial.q.end(), y);
  std::copy(initial.u.begin(), initial.u.end(), y + nq);
  rhs.init_sec(0.0, y);
  s.start(CV_BDF, cv_rhs, &user, 0.0, is.rtol, is.atol, is.max_steps, is.max_step, is.second_order_solver ? nq : 0);
  s.root_init(rhs.n_roots(), cv_root);
  // the ground impulse states enter no right-hand side component
  if (is.second_order_solver) s.set_inert_states({rhs.impulse_index(), rhs.impulse_index() + 1});
  if (is.jacobian != IntegratorSpec::Jacobian::difference_quotient && rhs.has_jacobian()) s.set_jacobian(cv_jacobian);

  SimulationResult res;
  if (sim.jump.enabled) res.standing_com_height_m = standing_com_height(sim);
  Run run(sim, rhs, y, res);
  run.start(0.0);
  EventLoopOptions lo;
  lo.t0 = 0.0;
  lo.t_end = sim.events.t_end;
  lo.dt_out = sim.dt_out;
  lo.stop_at_output_times = true;
  lo.max_restarts = is.max_restarts;
  lo.state_name = [&model, &rhs](int i) -> std::string {
    const int nq = model.nq(), nu = model.nu();
    if (i < nq) return model.q_names()[i];
    if (i < nq + nu) return model.u_names()[i - nq];
    if (i < rhs.impulse_index()) return fmt::format("theta_cc of generator {}", i - nq - nu);
    return i == rhs.impulse_index() ? "impulse_y" : "impulse_z";
  };
  EventLoopStats st;
  try {
    st = run_event_loop(s, rhs.n_roots(), lo, run);
  } catch (const std::runtime_error& e) {
    throw SimulationFailure(e.what(), run.failed_at(), std::move(res.columns), std::move(res.rows));
  }
  run.finish();
  // peak metrics: the time of each peak as its own metric after it
  std::vector<SimulationResult::Metric> metrics;
  for (std::size_t k = 0; k < sim.metrics.size(); ++k) {
    metrics.push_back(res.metrics[k]);
    if (sim.metrics[k].kind == MetricSpec::Kind::peak && !sim.metrics[k].time_name.empty())
      metrics.push_back({sim.metrics[k].time_name, {}, {run.peak_times()[k]}});
  }
  res.metrics = std::move(metrics);
  res.t_final = st.t_final;
  res.steps = st.steps;
  res.jacobians = st.jacobians;
  res.newton_iterations = st.newton_iterations;
  res.error_test_failures = st.error_test_failures;
  res.events = st.events;
  res.solver_restarts = st.restarts;
  res.rhs_evaluations = user.calls;
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

const SimulationResult::Metric* SimulationResult::metric(const std::string& name) const {
  for (const Metric& m : metrics)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace kanegen::simulate
