// kanegen biomech: torque generators on joint coordinates (thesis §5.4.7, Table 5.5)
#include "kanegen/biomech/generators.h"

#include <stdexcept>

#include "laws.h"

namespace kanegen::biomech {

std::size_t GeneratorSet::index(const std::string& name) const {
  for (std::size_t i = 0; i < generators.size(); ++i)
    if (generators[i].name == name) return i;
  throw std::out_of_range("no torque generator named '" + name + "'");
}

void generator_kinematics(const GeneratorSet& set, const double* q, const double* u, double* theta,
                          double* omega) noexcept {
  for (std::size_t i = 0; i < set.generators.size(); ++i) {
    const TorqueGenerator& g = set.generators[i];
    // primary Table 5.5 angle: theta = offset + gain q, omega = -gain u (positive concentric)
    const int jp = g.primary.joint;
    double th = g.primary.offset + g.primary.gain * q[jp];
    double om = -g.primary.gain * u[jp];
    // biarticular: theta_B = theta_P + r theta_S, omega_B = omega_P + r omega_S (§6.5.2)
    if (g.kind == GeneratorKind::biarticular_lewis2011) {
      const int js = g.secondary.joint;
      th += g.r * (g.secondary.offset + g.secondary.gain * q[js]);
      om += g.r * (-g.secondary.gain * u[js]);
    }
    theta[i] = th;
    omega[i] = om;
  }
}

double generator_torque_angle(const TorqueGenerator& g, double theta) noexcept {
  return laws::generator_torque_angle(g, theta);
}

double generator_max_torque(const TorqueGenerator& g, double theta, double omega) noexcept {
  return laws::generator_max_torque(g, theta, omega);
}

void add_joint_torques(const GeneratorSet& set, const double* torque, double* tau) noexcept {
  const double f = set.bilateral_factor;
  for (std::size_t i = 0; i < set.generators.size(); ++i) {
    const TorqueGenerator& g = set.generators[i];
    // tau = -gain f T at the primary joint (so that tau u = f T omega), f = both limbs
    tau[g.primary.joint] -= g.primary.gain * f * torque[i];
    // the biarticular muscle's torque at its secondary joint is r T (same force, moment arm r d_P)
    if (g.kind == GeneratorKind::biarticular_lewis2011 && g.secondary_torque)
      tau[g.secondary.joint] -= g.secondary.gain * g.r * f * torque[i];
  }
}

void net_joint_torques_direct(const GeneratorSet& set, const double* act, const double* q, const double* u,
                              double* tau, double* torque_out) noexcept {
  // fixed-size scratch: the set never exceeds kMaxGenerators (checked at load)
  double theta[kMaxGenerators], omega[kMaxGenerators], torque[kMaxGenerators] = {};
  const std::size_t n = set.generators.size() < kMaxGenerators ? set.generators.size() : kMaxGenerators;
  generator_kinematics(set, q, u, theta, omega);
  for (std::size_t i = 0; i < n; ++i) torque[i] = act[i] * generator_max_torque(set.generators[i], theta[i], omega[i]);
  add_joint_torques(set, torque, tau);
  if (torque_out)
    for (std::size_t i = 0; i < n; ++i) torque_out[i] = torque[i];
}

void net_joint_torques_sec(const GeneratorSet& set, const double* act, const double* q, const double* u,
                           const double* theta_cc, double* tau, double* theta_cc_rate,
                           double* torque_out) noexcept {
  double theta[kMaxGenerators], omega[kMaxGenerators], torque[kMaxGenerators] = {};
  const std::size_t n = set.generators.size() < kMaxGenerators ? set.generators.size() : kMaxGenerators;
  generator_kinematics(set, q, u, theta, omega);
  for (std::size_t i = 0; i < n; ++i) {
    const TorqueGenerator& g = set.generators[i];
    // SEC torque (eqs 5.24, 5.26, 5.27), then the CC velocity carrying it (eq 5.25)
    torque[i] = sec_torque_lewis2011(g.sec_stiffness, theta[i], theta_cc[i]);
    const double w_cc = cc_velocity_lewis2011(g.inverse, act[i], generator_torque_angle(g, theta[i]),
                                              differential_activation_forrester2011(g.f.tv.p, omega[i]), torque[i]);
    theta_cc_rate[i] = -w_cc;
  }
  add_joint_torques(set, torque, tau);
  if (torque_out)
    for (std::size_t i = 0; i < n; ++i) torque_out[i] = torque[i];
}

void sec_initial_theta_cc(const GeneratorSet& set, const double* act, const double* q, const double* u,
                          double* theta_cc) noexcept {
  double theta[kMaxGenerators], omega[kMaxGenerators];
  const std::size_t n = set.generators.size() < kMaxGenerators ? set.generators.size() : kMaxGenerators;
  generator_kinematics(set, q, u, theta, omega);
  for (std::size_t i = 0; i < n; ++i) {
    const TorqueGenerator& g = set.generators[i];
    theta_cc[i] = sec_equilibrium_theta_cc(g.sec_stiffness, theta[i], act[i] * generator_max_torque(g, theta[i], omega[i]));
  }
}

void activation_levels(const std::vector<ActivationQuinticYeadonHiley2000>& profiles, double t,
                       double* act) noexcept {
  for (std::size_t i = 0; i < profiles.size(); ++i) act[i] = profiles[i].level(t);
}

}  // namespace kanegen::biomech
