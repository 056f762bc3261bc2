// the reference drop-jump driver: right-hand side, CVODE with contact events, take-off, outputs.
#include "legacy_drop_jump.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "kanegen/csv.h"
#include "kanegen/cvode_session.h"

namespace kanegen::legacy {
namespace {

constexpr const char* kJointQ[6] = {"q22", "q23", "q24", "q25", "q26", "q27"};
constexpr const char* kJointU[6] = {"u22", "u23", "u24", "u25", "u26", "u27"};
constexpr const char* kJointInput[6] = {"rmtptq", "ranktq", "rknetq", "rhiptq", "rshotq", "relbtq"};
constexpr const char* kPoint[3] = {"1", "3", "5"};

int need(int i, const std::string& what, const Model& m) {
  if (i < 0) throw std::runtime_error(fmt::format("drop-jump driver: model '{}' has no {}", m.name(), what));
  return i;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
DropJumpRhs::DropJumpRhs(const Model& model, const DropJumpSetup& setup, const DropJumpOptions& options)
    : model_(model), setup_(setup), opt_(options), data_(model) {
  nq_ = model.nq();
  nu_ = model.nu();
  const int ngen = static_cast<int>(setup.generators.generators.size());
  nsec_ = (opt_.torques && opt_.sec) ? ngen : 0;
  n_ = nq_ + nu_ + nsec_ + 2;  // + the ground impulse (y, z)
  if (setup.p.size() != static_cast<size_t>(model.np()))
    throw std::invalid_argument(fmt::format("drop-jump driver: {} parameters, model '{}' needs {}", setup.p.size(),
                                            model.name(), model.np()));
  if (opt_.torques && setup.activations.profiles.size() != static_cast<size_t>(ngen))
    throw std::invalid_argument("drop-jump driver: one activation profile per generator needed");
  r_.assign(model.nr(), 0.0);
  y_out_.assign(model.ny(), 0.0);
  zeros_.assign(nu_, 0.0);
  act_.assign(ngen, 0.0);
  gen_torque_.assign(ngen, 0.0);
  cc_rate_.assign(ngen, 0.0);
  for (int j = 0; j < 6; ++j) {
    iq_[j] = need(model.q_index(kJointQ[j]), std::string("coordinate ") + kJointQ[j], model);
    iu_[j] = need(model.u_index(kJointU[j]), std::string("speed ") + kJointU[j], model);
    itau_[j] = need(model.input_index(kJointInput[j]), std::string("input ") + kJointInput[j], model);
  }
  for (int i = 0; i < 3; ++i) {
    const std::string n = kPoint[i];
    const char* names[4] = {"pop", "pop", "vop", "vop"};
    for (int k = 0; k < 4; ++k) {
      const std::string o = names[k] + n + (k % 2 ? "_y" : "_x");
      pt_[i][k] = need(model.output_index(o), "output " + o, model);
    }
    iry_[i] = need(model.input_index("ry" + n), "input ry" + n, model);
    irz_[i] = need(model.input_index("rz" + n), "input rz" + n, model);
  }
  // the model's "contact" output group, when it holds the twelve contact outputs: pt_ then
  // indexes into the group's own values
  const int g = model.output_group_index("contact");
  if (g >= 0) {
    const kanegen_output_group& grp = model.output_group(g);
    for (int i = 0; i < 3; ++i)
      for (int& idx : pt_[i]) {
        const int* at = std::find(grp.outputs, grp.outputs + grp.n, idx);
        if (at == grp.outputs + grp.n)
          throw std::runtime_error(fmt::format("drop-jump driver: output group 'contact' of model '{}' lacks "
                                               "output '{}'", model.name(), model.output_names()[idx]));
        idx = static_cast<int>(at - grp.outputs);
      }
    contact_group_ = &grp;
    group_out_.assign(grp.n, 0.0);
  }
}

void DropJumpRhs::points(double t, const double* y, std::array<biomech::PointState, 3>& s) noexcept {
  // position and velocity outputs only: they do not depend on u' (zeros) or r. With the model's
  // output group "contact" only those are evaluated (into y_out_ at their own indices)
  const double* v = y_out_.data();
  if (contact_group_) {
    contact_group_->evaluate(t, y, y + nq_, zeros_.data(), r_.data(), setup_.p.data(), group_out_.data());
    v = group_out_.data();
  } else {
    model_.abi().outputs(t, y, y + nq_, zeros_.data(), r_.data(), setup_.p.data(), y_out_.data());
  }
  // pt_[i] = the indices of point i's y, z, ydot, zdot in v
  for (int i = 0; i < 3; ++i) s[i] = {v[pt_[i][0]], v[pt_[i][1]], v[pt_[i][2]], v[pt_[i][3]]};
}

void DropJumpRhs::point_heights(double t, const double* y, double* z) noexcept {
  std::array<biomech::PointState, 3> s;
  points(t, y, s);
  for (int i = 0; i < 3; ++i) {
    z[i] = s[i].z;
    // the clamp of the vertical force (N / 1000 in contact; +1 above ground): where it switches on
    // or off the force's slope jumps, so the integration restarts there
    const biomech::ContactVertical& v = i == kHeel ? setup_.contact.heel : setup_.contact.toe_mtp;
    z[4 + i] = (opt_.contact && setup_.contact.options.clamp_vertical_nonnegative &&
                setup_.contact.options.clamp_smoothing_N == 0 && s[i].z < 0 && clamp_root_on_[i])
                   ? biomech::vertical_force_unclamped(v, setup_.contact.options, s[i]) * 1e-3
                   : 1.0;
  }
  z[3] = t - opt_.takeoff_min_time;
}

void DropJumpRhs::contact_forces(double t, const double* y) noexcept {
  std::array<biomech::PointState, 3> s;
  points(t, y, s);
  for (int i = 0; i < 3; ++i) {
    biomech::ContactForce f;
    if (opt_.contact) {
      const biomech::ContactVertical& v = i == kHeel ? setup_.contact.heel : setup_.contact.toe_mtp;
      f = biomech::ground_contact_mcerlain_naylor2017(v, setup_.contact.horizontal, setup_.contact.options, s[i],
                                                      anchors_[i]);
    }
    r_[iry_[i]] = f.fy;
    r_[irz_[i]] = f.fz;
  }
}

int DropJumpRhs::evaluate(double t, const double* y, double* ydot) noexcept {
  ++evaluations_;
  const double* q = y;
  const double* u = y + nq_;
  // 1-2. ground contact at toe, MTP, heel (into the ground-force inputs)
  contact_forces(t, y);
  // 3. joint torques: generators (activation x maximal torque, SEC or direct) + passive
  for (int j = 0; j < 6; ++j) {
    jq_[j] = q[iq_[j]];
    ju_[j] = u[iu_[j]];
    tau_[j] = 0;
  }
  if (opt_.torques) {
    biomech::activation_levels(setup_.activations.profiles, t, act_.data());
    if (nsec_ > 0)
      biomech::net_joint_torques_sec(setup_.generators, act_.data(), jq_.data(), ju_.data(), y + nq_ + nu_,
                                     tau_.data(), cc_rate_.data(), gen_torque_.data());
    else
      biomech::net_joint_torques_direct(setup_.generators, act_.data(), jq_.data(), ju_.data(), tau_.data(),
                                        gen_torque_.data());
  }
  if (opt_.passive) setup_.passive.add_joint_torques(jq_.data(), tau_.data());
  for (int j = 0; j < 6; ++j) r_[itau_[j]] = tau_[j];
  // 4. forward dynamics
  if (!forward_dynamics(model_, data_, t, q, u, r_.data(), setup_.p.data())) return 1;
  for (int i = 0; i < nq_; ++i) ydot[i] = data_.qdot[i];
  for (int i = 0; i < nu_; ++i) ydot[nq_ + i] = data_.udot[i];
  for (int i = 0; i < nsec_; ++i) ydot[nq_ + nu_ + i] = cc_rate_[i];
  // the ground impulse: J' = sum of the ground forces
  ydot[n_ - 2] = ydot[n_ - 1] = 0;
  for (int i = 0; i < 3; ++i) {
    ydot[n_ - 2] += r_[iry_[i]];
    ydot[n_ - 1] += r_[irz_[i]];
  }
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(ydot[i])) return 1;
  return 0;
}

void DropJumpRhs::init_sec(double t, double* y) noexcept {
  if (nsec_ == 0) return;
  for (int j = 0; j < 6; ++j) {
    jq_[j] = y[iq_[j]];
    ju_[j] = y[nq_ + iu_[j]];
  }
  biomech::activation_levels(setup_.activations.profiles, t, act_.data());
  biomech::sec_initial_theta_cc(setup_.generators, act_.data(), jq_.data(), ju_.data(), y + nq_ + nu_);
}

// ---------------------------------------------------------------------------------------------
namespace {

struct CvodeUser {
  DropJumpRhs* rhs;
  long calls = 0;
};

int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<CvodeUser*>(user);
  ++c->calls;
  return c->rhs->evaluate(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

int cv_root(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  static_cast<CvodeUser*>(user)->rhs->point_heights(t, N_VGetArrayPointer(y), g);
  return 0;
}

// output columns (index into the model outputs, or a derived quantity)
struct Recorder {
  const Model& m;
  std::vector<std::string> names;
  std::vector<int> out;  // model output index per column (-1: derived / missing)
  int i_grfz = -1, i_cy = -1, i_cvy = -1, i_cx = -1;
  std::array<int, 6> i_acc{};
  std::array<int, 11> i_str{};  // stretch1..10, stretch_mt
  explicit Recorder(const Model& model) : m(model) {
    const char* cols[] = {"GRFy", "GRFz", "CoP", "ACA", "AEC", "AGE", "AIG", "ALJ", "ARL", "orientation", "poCM_x",
                          "poCM_y", "vocm_x", "vocm_y", "aop29", "aop30", "aop31", "aop32", "aop33", "aop34",
                          "stretch7", "stretch8", "stretch9", "stretch_mt", "stretch10", "stretch1", "stretch2",
                          "stretch3", "stretch4", "stretch5", "stretch6", "KECM", "PECM", "PEsT", "TENERGY"};
    const char* label[] = {"grf_y_N", "grf_z_N", "cop_x_m", "mtp_rad", "ankle_rad", "knee_rad", "hip_rad",
                           "shoulder_rad", "elbow_rad", "orientation_rad", "com_x_m", "com_y_m", "com_vx_m_s",
                           "com_vy_m_s", "acc_mtp_m_s2", "acc_distal_shank_m_s2", "acc_proximal_shank_m_s2",
                           "acc_distal_thigh_m_s2", "acc_l5_m_s2", "acc_c7_m_s2", "def_ankle_m", "def_knee_m",
                           "def_hip_m", "def_mid_trunk_m", "def_shoulder_m", "wob_shank_distal_m",
                           "wob_shank_proximal_m", "wob_thigh_distal_m", "wob_thigh_proximal_m",
                           "wob_trunk_proximal_m", "wob_trunk_distal_m", "ke_J", "pe_gravity_J", "pe_springs_J",
                           "energy_total_J"};
    names.push_back("time_s");
    out.push_back(-1);
    for (size_t k = 0; k < sizeof(cols) / sizeof(cols[0]); ++k) {
      names.push_back(label[k]);
      out.push_back(m.output_index(cols[k]));
    }
    for (const char* n : {"torque_mtp_Nm", "torque_ankle_Nm", "torque_knee_Nm", "torque_hip_Nm", "torque_shoulder_Nm",
                          "torque_elbow_Nm", "compression_toe_m", "compression_mtp_m", "compression_heel_m",
                          "slip_toe_m", "slip_mtp_m", "slip_heel_m"}) {
      names.push_back(n);
      out.push_back(-1);
    }
    i_grfz = m.output_index("GRFz");
    i_cx = m.output_index("poCM_x");
    i_cy = m.output_index("poCM_y");
    i_cvy = m.output_index("vocm_y");
    for (int k = 0; k < 6; ++k) i_acc[k] = m.output_index(fmt::format("aop{}", 29 + k));
    for (int k = 0; k < 10; ++k) i_str[k] = m.output_index(fmt::format("stretch{}", k + 1));
    i_str[10] = m.output_index("stretch_mt");
  }
};

double at(const Eigen::VectorXd& y, int i) { return i >= 0 ? y[i] : std::numeric_limits<double>::quiet_NaN(); }

}  // namespace

DropJumpResult simulate_drop_jump(const Model& model, const DropJumpSetup& setup, const ModelState& initial,
                                  const DropJumpOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (initial.q.size() != static_cast<size_t>(model.nq()) || initial.u.size() != static_cast<size_t>(model.nu()))
    throw std::invalid_argument("simulate_drop_jump: wrong initial state size");
  DropJumpRhs rhs(model, setup, opt);
  CvodeUser user{&rhs};
  const int nq = model.nq(), nu = model.nu(), n = rhs.size();

  CvodeSession s(n);
  double* y = s.y();
  std::copy(initial.q.begin(), initial.q.end(), y);
  std::copy(initial.u.begin(), initial.u.end(), y + nq);
  rhs.init_sec(0.0, y);
  s.start(CV_BDF, cv_rhs, &user, 0.0, opt.rtol, opt.atol, 200000, opt.max_step, opt.second_order_solver ? nq : 0);
  s.root_init(7, cv_root);
  // the ground impulse states enter no right-hand side component
  if (opt.second_order_solver) s.set_inert_states({rhs.impulse_index(), rhs.impulse_index() + 1});
  const double* J = y + rhs.impulse_index();  // the cumulative ground impulse (y, z) states

  DropJumpResult res;
  Recorder rec(model);
  // per-generator torque (N m, >= 0 in its own direction) and activation columns, after the fixed ones
  const size_t n_fixed = rec.names.size();
  const size_t ngen = setup.generators.generators.size();
  if (opt.torques)
    for (const auto& g : setup.generators.generators) {
      rec.names.push_back("gen_" + g.name + "_Nm");
      rec.names.push_back("act_" + g.name);
    }
  const size_t i_impulse = rec.names.size();
  rec.names.push_back("impulse_y_Ns");  // integral of grf_y_N from touchdown
  rec.names.push_back("impulse_z_Ns");
  res.columns = rec.names;
  res.has_compliant_joints = model.q_index("q13") >= 0;
  res.standing_com_height_m = standing_com_height(model, setup.p);
  const int ig = model.parameter_index("g");
  const double gabs = ig >= 0 ? std::fabs(setup.p[ig]) : 9.81;

  // contact state and anchors at touchdown
  std::array<biomech::PointState, 3> ps;
  std::array<bool, 3> contact{};
  rhs.points(0.0, y, ps);
  for (int i = 0; i < 3; ++i) {
    contact[i] = ps[i].z < 0 || (ps[i].z <= 1e-12 && ps[i].zdot < 0);
    if (contact[i]) rhs.anchors()[i] = {true, ps[i].y};
  }
  TakeoffTracker tracker(opt.takeoff_min_time);
  tracker.start(0.0, contact[0] || contact[1] || contact[2]);
  res.first_touchdown_s = (contact[0] || contact[1] || contact[2]) ? 0.0 : std::numeric_limits<double>::quiet_NaN();

  std::vector<double> ydot(n), row(rec.names.size());
  double peak_acc[6] = {0, 0, 0, 0, 0, 0};
  const bool reanchor = setup.contact.reanchor_each_touch;
  Eigen::VectorXd yo(model.ny());

  // statistics (and a CSV row when `write`) at an accepted state
  auto observe = [&](double t, bool write) {
    rhs.evaluate(t, y, ydot.data());  // inputs and u' at this state
    const Data& d = rhs.data();
    model.abi().outputs(t, y, y + nq, d.udot.data(), rhs.inputs().data(), setup.p.data(), yo.data());
    rhs.points(t, y, ps);
    const double grfz = at(yo, rec.i_grfz);
    if (grfz > res.peak_grf_vertical_N) {
      res.peak_grf_vertical_N = grfz;
      res.time_of_peak_grf_s = t;
    }
    std::array<double, 3> slip{};
    for (int i = 0; i < 3; ++i) {
      res.max_compression_m[i] = std::max(res.max_compression_m[i], -ps[i].z);
      if (rhs.anchors()[i].touched && ps[i].z < 0) {
        slip[i] = ps[i].y - rhs.anchors()[i].y0;
        res.max_horizontal_slip_m[i] = std::max(res.max_horizontal_slip_m[i], std::fabs(slip[i]));
      }
    }
    const int defs[8][2] = {{6, -1}, {7, -1}, {8, -1}, {10, -1}, {9, -1}, {0, 1}, {2, 3}, {4, 5}};
    for (int k = 0; k < 8; ++k) {
      double v = at(yo, rec.i_str[defs[k][0]]);
      if (defs[k][1] >= 0) v = std::max(v, at(yo, rec.i_str[defs[k][1]]));
      if (std::isfinite(v)) res.max_deformation_m[k] = std::max(res.max_deformation_m[k], v);
    }
    if (t <= opt.accel_window + 1e-12)
      for (int k = 0; k < 6; ++k) peak_acc[k] = std::max(peak_acc[k], at(yo, rec.i_acc[k]));
    if (!write) return;
    row[0] = t;
    for (size_t c = 1; c < rec.out.size(); ++c) row[c] = rec.out[c] >= 0 ? yo[rec.out[c]] : 0.0;
    const size_t base = n_fixed - 6;
    for (int j = 0; j < 6; ++j) row[base - 6 + j] = rhs.inputs()[model.input_index(kJointInput[j])];
    for (int i = 0; i < 3; ++i) {
      row[base + i] = std::max(0.0, -ps[i].z);
      row[base + 3 + i] = slip[i];
    }
    if (opt.torques)
      for (size_t g = 0; g < ngen; ++g) {
        row[n_fixed + 2 * g] = rhs.generator_torques()[g];
        row[n_fixed + 2 * g + 1] = rhs.activation()[g];
      }
    row[i_impulse] = J[0];
    row[i_impulse + 1] = J[1];
    res.rows.push_back(row);
  };
  auto takeoff = [&](double t) {
    rhs.evaluate(t, y, ydot.data());
    model.abi().outputs(t, y, y + nq, rhs.data().udot.data(), rhs.inputs().data(), setup.p.data(), yo.data());
    res.taken_off = true;
    res.contact_time_s = t;
    res.takeoff_com_height_m = at(yo, rec.i_cy);
    res.takeoff_com_vx = at(yo, rec.i_cx >= 0 ? model.output_index("vocm_x") : -1);
    res.takeoff_com_vy = at(yo, rec.i_cvy);
    const double vy = res.takeoff_com_vy;
    res.jump_height_m = res.takeoff_com_height_m + (vy > 0 ? vy * vy / (2 * gabs) : 0.0) - res.standing_com_height_m;
  };

  // solver statistics of the current CVODE run, added before each restart and at the end
  auto add_stats = [&]() {
    long nst = 0, nje = 0, nni = 0, netf = 0;
    CVodeGetNumSteps(s.mem(), &nst);
    CVodeGetNumJacEvals(s.mem(), &nje);
    CVodeGetNumNonlinSolvIters(s.mem(), &nni);
    CVodeGetNumErrTestFails(s.mem(), &netf);
    res.steps += nst;
    res.jacobians += nje;
    res.newton_iterations += nni;
    res.error_test_failures += netf;
  };
  constexpr int kClampBurst = 4;
  constexpr double kClampBurstWindow = 1e-4;  // s
  std::array<int, 3> clamp_burst{};
  std::array<double, 3> clamp_last{-1, -1, -1};
  // point i touched down (on) or lifted off at t, found by an event or at an output time: its
  // contact flag, its anchor (the first touch holds unless reanchor_each_touch) and its clamp event
  auto set_contact = [&](int i, bool on, double t) {
    contact[i] = on;
    if (on) {
      if (!rhs.anchors()[i].touched || reanchor) rhs.anchors()[i] = {true, ps[i].y};
      if (!std::isfinite(res.first_touchdown_s)) res.first_touchdown_s = t;
    }
    rhs.set_clamp_event(i, true);
    clamp_burst[i] = 0;
  };
  observe(0.0, true);
  double t = 0, last_restart_t = -1;
  bool done = false;
  for (long k = 1; !done; ++k) {
    const double tout = std::min(k * opt.dt_out, opt.t_end);
    for (;;) {
      // stop at the output time: samples are accepted steps, not interpolants of a longer step
      cvode_check(CVodeSetStopTime(s.mem(), tout), "CVodeSetStopTime");
      const int flag = CVode(s.mem(), tout, s.vector(), &t, CV_NORMAL);
      // repeated error-test or convergence failures: restart from the last accepted state (t, y)
      // with a fresh history and Jacobian, a few times, as long as the restarts make progress
      if ((flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE) && res.solver_restarts < opt.max_restarts &&
          t > last_restart_t) {
        ++res.solver_restarts;
        last_restart_t = t;
        add_stats();
        cvode_check(CVodeReInit(s.mem(), t, s.vector()), "CVodeReInit");
        continue;
      }
      if (flag < 0) {
        char* name = CVodeGetReturnFlagName(flag);  // allocated by SUNDIALS
        const std::string text = name ? name : "?";
        std::free(name);
        throw std::runtime_error(fmt::format("CVODE failed at t = {:.9g} (flag {}: {}; {} restarts): {}", t, flag,
                                             text, res.solver_restarts, s.last_error()));
      }
      if (flag != CV_ROOT_RETURN) break;
      // an event: a point touched down or lifted off, or t reached t_min
      ++res.events;
      int found[7] = {0, 0, 0, 0, 0, 0, 0};
      CVodeGetRootInfo(s.mem(), found);
      rhs.points(t, y, ps);
      // the clamp of a point's vertical force can chatter: where the damper would pull (the point
      // rising at about (k1 + k2|z|)/c with the body's free motion slower), the force slides along
      // zero and every step crosses it. After kClampBurst clamp events of one point, each within
      // kClampBurstWindow of the one before, the point's clamp event is switched off (CVODE steps
      // over the kink, as it did before the clamp was an event) until that point's next touchdown
      // or lift-off.
      for (int i = 0; i < 3; ++i) {
        if (found[4 + i] != 0) {
          clamp_burst[i] = t - clamp_last[i] < kClampBurstWindow ? clamp_burst[i] + 1 : 1;
          clamp_last[i] = t;
          if (clamp_burst[i] >= kClampBurst) {
            rhs.set_clamp_event(i, false);
            ++res.clamp_events_suspended;
          }
        }
        // height through 0: decreasing is a touchdown, increasing a lift-off
        if (found[i] != 0) set_contact(i, found[i] < 0, t);
      }
      observe(t, false);
      if (tracker.update(t, contact[0] || contact[1] || contact[2]) && opt.stop_at_takeoff) {
        takeoff(t);
        observe(t, true);
        done = true;
        break;
      }
      add_stats();
      cvode_check(CVodeReInit(s.mem(), t, s.vector()), "CVodeReInit");
      if (tout - t <= 1e-12 * std::max(1.0, std::fabs(t))) break;  // the event is at the output time
    }
    if (done) break;
    // output time: refresh the contact state where a root was missed (|z| clear of 0)
    rhs.points(t, y, ps);
    for (int i = 0; i < 3; ++i) {
      if (ps[i].z < -1e-9 && !contact[i]) set_contact(i, true, t);
      else if (ps[i].z > 1e-9 && contact[i]) set_contact(i, false, t);
    }
    observe(t, true);
    if (tracker.update(t, contact[0] || contact[1] || contact[2]) && opt.stop_at_takeoff) {
      takeoff(t);
      break;
    }
    if (tout >= opt.t_end) break;
  }
  add_stats();
  res.t_final = t;
  res.rhs_evaluations = user.calls;
  res.flight_time_before_min_s = tracker.flight_time_before_min();
  res.flights_before_min = tracker.flights_before_min();
  for (int k = 0; k < 5; ++k) res.peak_acceleration_pct_of_mtp[k] = peak_acc[0] > 0 ? 100 * peak_acc[k + 1] / peak_acc[0] : 0;
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

void PassiveTorqueRienerEdrich1999::add_joint_torques(const double* q, double* tau) const noexcept {
  constexpr double kPi = 3.14159265358979323846;
  // anatomical angles from the model's joint coordinates (docs/biomech.md)
  double m[3];
  const double pf = std::isfinite(ankle_offset_rad) ? q[1] + ankle_offset_rad : kPi + q[1] - ankle_neutral_rad;
  biomech::passive_moments_riener_edrich1999(pf, q[2], -q[3], m);
  const double f = bilateral_factor;
  tau[1] += f * m[0];
  tau[2] += f * m[1];
  tau[3] -= f * m[2];
  if (include_mtp) tau[0] += f * biomech::passive_mtp_moment_allen2010(q[0] - mtp_flat_rad, mtp_side);
}

DropJumpSetup setup_of(const simulate::Simulation& sim, bool scenario_arithmetic) {
  const char* joints[6] = {"mtp", "ankle", "knee", "hip", "shoulder", "elbow"};
  const char* points[3] = {"toe", "mtp", "heel"};
  if (sim.joints.size() != 6 || sim.contacts.size() != 3) throw std::invalid_argument("setup_of: not a drop-jump scenario");
  for (int j = 0; j < 6; ++j)
    if (sim.joints[j].name != joints[j]) throw std::invalid_argument("setup_of: joint order");
  for (int i = 0; i < 3; ++i)
    if (sim.contacts[i].name != points[i]) throw std::invalid_argument("setup_of: contact order");
  DropJumpSetup s;
  s.generators = sim.actuators.generators;
  for (const auto& a : sim.actuators.activations) s.activations.profiles.push_back(a.quintic);
  s.contact.toe_mtp = sim.contacts[kToe].vertical;
  s.contact.heel = sim.contacts[kHeel].vertical;
  s.contact.horizontal = sim.contacts[kToe].horizontal;
  s.contact.options = sim.ground.options;
  s.contact.reanchor_each_touch = sim.ground.reanchor_each_touch;
  s.p = sim.p;
  const double thetarfoot = sim.p.at(sim.model->parameter_index("thetarfoot"));
  s.passive.ankle_neutral_rad = 1.5707963267948966 + thetarfoot;
  s.passive.mtp_flat_rad = -thetarfoot;
  s.passive.bilateral_factor = sim.actuators.generators.bilateral_factor;
  s.passive.include_mtp = sim.passive.size() == 2;
  if (scenario_arithmetic) s.passive.ankle_offset_rad = sim.joints[1].offset;
  return s;
}

DropJumpOptions options_of(const simulate::Simulation& sim) {
  DropJumpOptions o;
  o.torques = sim.actuators.enabled;
  o.sec = sim.actuators.sec;
  o.passive = !sim.passive.empty();
  o.contact = sim.ground.enabled;
  o.rtol = sim.integrator.rtol;
  o.atol = sim.integrator.atol;
  o.max_step = sim.integrator.max_step;
  o.max_restarts = sim.integrator.max_restarts;
  o.second_order_solver = sim.integrator.second_order_solver;
  o.dt_out = sim.dt_out;
  o.t_end = sim.events.t_end;
  o.takeoff_min_time = sim.events.takeoff_min_time;
  o.stop_at_takeoff = sim.events.stop_at_takeoff;
  return o;
}

}  // namespace kanegen::legacy
