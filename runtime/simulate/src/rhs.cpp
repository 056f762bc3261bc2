// kanegen simulate: the right-hand side of a resolved scenario (simulation.h)
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "kanegen/simulate/simulation.h"

namespace kanegen::simulate {

SimulationRhs::SimulationRhs(const Simulation& sim) : sim_(sim), model_(*sim.model), data_(*sim.model) {
  nq_ = model_.nq();
  nu_ = model_.nu();
  const int nact = static_cast<int>(sim.actuators.generators.generators.size());
  nsec_ = (sim.actuators.enabled && sim.actuators.sec) ? nact : 0;
  n_ = nq_ + nu_ + nsec_ + 2;  // + the ground impulse (horizontal, vertical)
  if (sim.p.size() != static_cast<size_t>(model_.np()))
    throw std::invalid_argument(fmt::format("simulation: {} parameters, model '{}' needs {}", sim.p.size(),
                                            model_.name(), model_.np()));
  const std::size_t nj = sim.joints.size(), nc = sim.contacts.size();
  r_.assign(model_.nr(), 0.0);
  out_.assign(model_.ny(), 0.0);
  zeros_.assign(nu_, 0.0);
  act_.assign(nact, 0.0);
  torque_.assign(nact, 0.0);
  cc_rate_.assign(nact, 0.0);
  jq_.assign(nj, 0.0);
  ju_.assign(nj, 0.0);
  tau_.assign(nj, 0.0);
  ps_.assign(nc, {});
  anchors_.assign(nc, {});
  clamp_on_.assign(nc, 1);
  for (const ContactElement& c : sim.contacts) pt_.push_back(c.outputs);
  if (sim.ground.output_group >= 0) {
    group_ = &model_.output_group(sim.ground.output_group);
    out_.assign(group_->n, 0.0);
    for (auto& idx : pt_)
      for (int& k : idx) k = static_cast<int>(std::find(group_->outputs, group_->outputs + group_->n, k) - group_->outputs);
  }
  allocate_jacobian();
}

void SimulationRhs::points(double t, const double* y, std::vector<biomech::PointState>& s) noexcept {
  // position and velocity outputs do not depend on u' (zeros) or r; with an output group only it
  // is evaluated (pt_ indexes into it)
  if (group_) group_->evaluate(t, y, y + nq_, zeros_.data(), r_.data(), sim_.p.data(), out_.data());
  else model_.abi().outputs(t, y, y + nq_, zeros_.data(), r_.data(), sim_.p.data(), out_.data());
  for (std::size_t i = 0; i < pt_.size(); ++i) s[i] = {out_[pt_[i][0]], out_[pt_[i][1]], out_[pt_[i][2]], out_[pt_[i][3]]};
}

void SimulationRhs::roots(double t, const double* y, double* z) noexcept {
  points(t, y, ps_);
  const std::size_t nc = sim_.contacts.size();
  const biomech::ContactOptions& opt = sim_.ground.options;
  const bool exact_clamp = sim_.ground.enabled && opt.clamp_vertical_nonnegative && opt.clamp_smoothing_N == 0;
  for (std::size_t i = 0; i < nc; ++i) {
    z[i] = ps_[i].z;
    // the clamp of the vertical force (kN in contact; +1 above ground): where it switches on or
    // off the force's slope jumps, so the integration restarts there
    z[nc + 1 + i] = (exact_clamp && ps_[i].z < 0 && clamp_on_[i])
                        ? biomech::vertical_force_unclamped(sim_.contacts[i].vertical, opt, ps_[i]) * 1e-3
                        : 1.0;
  }
  z[nc] = t - takeoff_earliest_;
}

void SimulationRhs::contact_forces(double t, const double* y) noexcept {
  if (sim_.contacts.empty()) return;
  points(t, y, ps_);
  for (std::size_t i = 0; i < sim_.contacts.size(); ++i) {
    const ContactElement& c = sim_.contacts[i];
    biomech::ContactForce f;
    if (sim_.ground.enabled)
      f = biomech::ground_contact_mcerlain_naylor2017(c.vertical, c.horizontal, sim_.ground.options, ps_[i],
                                                      anchors_[i]);
    r_[c.force_horizontal] = f.fy;
    r_[c.force_vertical] = f.fz;
  }
}

void SimulationRhs::joint_torques(double t, const double* y) noexcept {
  const std::size_t nj = sim_.joints.size();
  if (nj == 0) return;
  const double* q = y;
  const double* u = y + nq_;
  for (std::size_t j = 0; j < nj; ++j) {
    jq_[j] = q[sim_.joints[j].q];
    ju_[j] = u[sim_.joints[j].u];
    tau_[j] = 0;
  }
  const ActuatorSpec& a = sim_.actuators;
  if (a.enabled && !a.generators.generators.empty()) {
    for (std::size_t i = 0; i < a.activations.size(); ++i) act_[i] = a.activations[i].level(t);
    if (nsec_ > 0)
      biomech::net_joint_torques_sec(a.generators, act_.data(), jq_.data(), ju_.data(), y + nq_ + nu_, tau_.data(),
                                     cc_rate_.data(), torque_.data());
    else
      biomech::net_joint_torques_direct(a.generators, act_.data(), jq_.data(), ju_.data(), tau_.data(), torque_.data());
  }
  // passive moments on the anatomical angles -> generalised torques (d angle / d q = sign)
  auto anatomical = [&](int j) { return sim_.joints[j].sign * jq_[j] + sim_.joints[j].offset; };
  for (const PassiveElement& p : sim_.passive) {
    const double f = p.bilateral_factor;
    if (p.law == PassiveElement::Law::riener_edrich1999) {
      double m[3];
      biomech::passive_moments_riener_edrich1999(anatomical(p.joints[0]), anatomical(p.joints[1]),
                                                 anatomical(p.joints[2]), m);
      for (int k = 0; k < 3; ++k) tau_[p.joints[k]] += sim_.joints[p.joints[k]].sign * (f * m[k]);
    } else {
      const int j = p.joints[0];
      tau_[j] += sim_.joints[j].sign * (f * biomech::passive_mtp_moment_allen2010(anatomical(j), p.side));
    }
  }
  for (std::size_t j = 0; j < nj; ++j)
    if (sim_.joints[j].torque >= 0) r_[sim_.joints[j].torque] = tau_[j];
}

int SimulationRhs::evaluate(double t, const double* y, double* ydot) noexcept {
  contact_forces(t, y);
  joint_torques(t, y);
  if (!forward_dynamics(model_, data_, t, y, y + nq_, r_.data(), sim_.p.data())) return 1;
  for (int i = 0; i < nq_; ++i) ydot[i] = data_.qdot[i];
  for (int i = 0; i < nu_; ++i) ydot[nq_ + i] = data_.udot[i];
  for (int i = 0; i < nsec_; ++i) ydot[nq_ + nu_ + i] = cc_rate_[i];
  // the ground impulse: J' = the summed contact forces
  ydot[n_ - 2] = ydot[n_ - 1] = 0;
  for (const ContactElement& c : sim_.contacts) {
    ydot[n_ - 2] += r_[c.force_horizontal];
    ydot[n_ - 1] += r_[c.force_vertical];
  }
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(ydot[i])) return 1;
  return 0;
}

void SimulationRhs::init_sec(double t, double* y) noexcept {
  if (nsec_ == 0) return;
  for (std::size_t j = 0; j < sim_.joints.size(); ++j) {
    jq_[j] = y[sim_.joints[j].q];
    ju_[j] = y[nq_ + sim_.joints[j].u];
  }
  const ActuatorSpec& a = sim_.actuators;
  for (std::size_t i = 0; i < a.activations.size(); ++i) act_[i] = a.activations[i].level(t);
  biomech::sec_initial_theta_cc(a.generators, act_.data(), jq_.data(), ju_.data(), y + nq_ + nu_);
}

}  // namespace kanegen::simulate
