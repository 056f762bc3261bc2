// kanegen simulate: the Jacobian of the scenario's right-hand side (simulation.h)
//
// y = [q; u; theta_cc; J], ydot = [G(q, u); u'; theta_cc'; the summed contact forces]. The inputs r
// are functions of the state: contact forces of the elements' positions and velocities (outputs of
// q, u), joint torques of the joint angles and rates and theta_cc. With R = F - M u',
//   du'/dq = M^-1 (dR/dq + dF/dr dr/dq),  du'/du = M^-1 (dF/du + dF/dr dr/du),
//   du'/d theta_cc = M^-1 dF/dr dr/d theta_cc,
// M factorised once. The ground impulse enters nothing: its columns are zero.
#include "kanegen/biomech/derivatives.h"
#include "kanegen/simulate/simulation.h"

namespace kanegen::simulate {

void SimulationRhs::allocate_jacobian() {
  has_jacobian_ = analytic_jacobian_missing(model_, sim_).empty();
  if (!has_jacobian_) return;
  const int nr = model_.nr(), nj = static_cast<int>(sim_.joints.size()), ng = group_ ? group_->n : 0;
  dr_dq_.setZero(nr, nq_);
  dr_du_.setZero(nr, nu_);
  dr_dcc_.setZero(nr, nsec_);
  group_dq_.setZero(ng, nq_);
  group_du_.setZero(ng, nu_);
  dtau_dq_.setZero(nj, nj);
  dtau_du_.setZero(nj, nj);
  dtau_dcc_.setZero(nj, nsec_);
  drate_dq_.setZero(nsec_, nj);
  drate_du_.setZero(nsec_, nj);
  drate_dcc_.assign(nsec_, 0.0);
  dudot_dq_.setZero(nu_, nq_);
  dudot_du_.setZero(nu_, nu_);
  dudot_dcc_.setZero(nu_, nsec_);
  ydot_.assign(n_, 0.0);
}

// d r / d (q, u) of each element's two force inputs: the contact law's derivatives by the point
// state times the output group's derivatives of that state
void SimulationRhs::contact_input_derivatives(double t, const double* y) noexcept {
  if (sim_.contacts.empty()) return;
  group_->jacobian(t, y, y + nq_, sim_.p.data(), group_dq_.data(), group_du_.data());
  for (std::size_t i = 0; i < sim_.contacts.size(); ++i) {
    const ContactElement& c = sim_.contacts[i];
    if (!sim_.ground.enabled) continue;
    const biomech::ContactForceDerivative d = biomech::ground_contact_mcerlain_naylor2017_derivative(
        c.vertical, c.horizontal, sim_.ground.options, ps_[i], anchors_[i]);
    for (int k = 0; k < 4; ++k) {
      const int row = pt_[i][k];
      dr_dq_.row(c.force_horizontal) += d.dfy[k] * group_dq_.row(row);
      dr_du_.row(c.force_horizontal) += d.dfy[k] * group_du_.row(row);
      dr_dq_.row(c.force_vertical) += d.dfz[k] * group_dq_.row(row);
      dr_du_.row(c.force_vertical) += d.dfz[k] * group_du_.row(row);
    }
  }
}

// the passive moments' derivatives into dtau_dq_: on anatomical angles a = sign q + offset,
// d tau_i / d q_k = sign_i f dm_i/da_k sign_k
void SimulationRhs::passive_derivatives() noexcept {
  auto anatomical = [&](int j) { return sim_.joints[j].sign * jq_[j] + sim_.joints[j].offset; };
  for (const PassiveElement& p : sim_.passive) {
    const double f = p.bilateral_factor;
    if (p.law == PassiveElement::Law::riener_edrich1999) {
      double m[3], dm[9];
      biomech::passive_moments_riener_edrich1999_derivative(anatomical(p.joints[0]), anatomical(p.joints[1]),
                                                            anatomical(p.joints[2]), m, dm);
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          dtau_dq_(p.joints[i], p.joints[k]) +=
              sim_.joints[p.joints[i]].sign * f * dm[3 * i + k] * sim_.joints[p.joints[k]].sign;
    } else {
      const int j = p.joints[0];
      const double s = sim_.joints[j].sign;
      dtau_dq_(j, j) += s * f * biomech::passive_mtp_moment_allen2010_slope(anatomical(j), p.side) * s;
    }
  }
}

// d r / d (q, u, theta_cc) of the joints' torque inputs: actuators and passive moments on the
// joints' angles (jq_, ju_ as evaluate() left them), then each joint's angle to its coordinate
void SimulationRhs::joint_input_derivatives(const double* y) noexcept {
  const std::size_t nj = sim_.joints.size();
  if (nj == 0) return;
  dtau_dq_.setZero();
  dtau_du_.setZero();
  dtau_dcc_.setZero();
  drate_dq_.setZero();
  drate_du_.setZero();
  const ActuatorSpec& a = sim_.actuators;
  if (a.enabled && !a.generators.generators.empty()) {
    if (nsec_ > 0)
      biomech::net_joint_torques_sec_derivative(a.generators, act_.data(), jq_.data(), ju_.data(), y + nq_ + nu_, nj,
                                                dtau_dq_.data(), dtau_du_.data(), dtau_dcc_.data(), drate_dq_.data(),
                                                drate_du_.data(), drate_dcc_.data());
    else
      biomech::net_joint_torques_direct_derivative(a.generators, act_.data(), jq_.data(), ju_.data(), nj,
                                                   dtau_dq_.data(), dtau_du_.data());
  }
  passive_derivatives();
  for (std::size_t j = 0; j < nj; ++j) {
    const int r = sim_.joints[j].torque;
    if (r < 0) continue;
    for (std::size_t k = 0; k < nj; ++k) {
      dr_dq_(r, sim_.joints[k].q) += dtau_dq_(j, k);
      dr_du_(r, sim_.joints[k].u) += dtau_du_(j, k);
    }
    for (int i = 0; i < nsec_; ++i) dr_dcc_(r, i) += dtau_dcc_(j, i);
  }
}

int SimulationRhs::jacobian(double t, const double* y, double* J) noexcept {
  if (!has_jacobian_) return 1;
  // the state's inputs, M and u' (and the elements' states, the actuators' activations)
  if (evaluate(t, y, ydot_.data()) != 0) return 1;
  if (!equation_derivatives(model_, data_, t, y, y + nq_, r_.data(), sim_.p.data())) return 1;
  dr_dq_.setZero();
  dr_du_.setZero();
  dr_dcc_.setZero();
  contact_input_derivatives(t, y);
  joint_input_derivatives(y);
  if (!factorize_mass_matrix(data_)) return 1;
  dudot_dq_.noalias() = data_.dR_dq;
  dudot_dq_.noalias() += data_.dF_dr * dr_dq_;
  data_.llt.solveInPlace(dudot_dq_);
  dudot_du_.noalias() = data_.dF_du;
  dudot_du_.noalias() += data_.dF_dr * dr_du_;
  data_.llt.solveInPlace(dudot_du_);
  if (nsec_ > 0) {
    dudot_dcc_.noalias() = data_.dF_dr * dr_dcc_;
    data_.llt.solveInPlace(dudot_dcc_);
  }
  fill_jacobian(J);
  for (int i = 0; i < n_ * n_; ++i)
    if (!std::isfinite(J[i])) return 1;
  return 0;
}

void SimulationRhs::fill_jacobian(double* Jp) const noexcept {
  Eigen::Map<Eigen::MatrixXd> J(Jp, n_, n_);
  J.setZero();
  const int c = nq_ + nu_;  // first theta_cc
  J.block(0, 0, nq_, nq_) = data_.dG_dq;
  J.block(0, nq_, nq_, nu_) = data_.dG_du;
  J.block(nq_, 0, nu_, nq_) = dudot_dq_;
  J.block(nq_, nq_, nu_, nu_) = dudot_du_;
  if (nsec_ > 0) J.block(nq_, c, nu_, nsec_) = dudot_dcc_;
  // theta_cc' rows: each generator's rate by its joints' coordinates and speeds and its own theta_cc
  for (int i = 0; i < nsec_; ++i) {
    for (std::size_t k = 0; k < sim_.joints.size(); ++k) {
      J(c + i, sim_.joints[k].q) += drate_dq_(i, k);
      J(c + i, nq_ + sim_.joints[k].u) += drate_du_(i, k);
    }
    J(c + i, c + i) = drate_dcc_[i];
  }
  // the impulse rows: the summed contact forces
  for (const ContactElement& e : sim_.contacts) {
    J.block(n_ - 2, 0, 1, nq_) += dr_dq_.row(e.force_horizontal);
    J.block(n_ - 2, nq_, 1, nu_) += dr_du_.row(e.force_horizontal);
    J.block(n_ - 1, 0, 1, nq_) += dr_dq_.row(e.force_vertical);
    J.block(n_ - 1, nq_, 1, nu_) += dr_du_.row(e.force_vertical);
  }
}

}  // namespace kanegen::simulate
